//! Windows: creation with an OSMesa context over an RGBA byte buffer, making
//! one current, and capturing a finished frame to PNG.

use crate::messages;
use crate::osmesa::Context;
use crate::state::{self, Callbacks, Glut, Window};
use crate::{gl, modes};

/// Depth/stencil/accum sizes a display mode asks for, as GLX on Mesa grants
/// them (measured with freeglut on Xvfb + llvmpipe): depth alone gets 32
/// bits, depth with stencil 24 + 8.
pub fn buffer_bits(mode: u32) -> (i32, i32, i32) {
    let stencil = if mode & modes::STENCIL != 0 { 8 } else { 0 };
    let depth = match (mode & modes::DEPTH != 0, stencil != 0) {
        (false, _) => 0,
        (true, false) => 32,
        (true, true) => 24,
    };
    let accum = if mode & modes::ACCUM != 0 { 16 } else { 0 };
    (depth, stencil, accum)
}

pub fn create(g: &mut Glut, title: &str, parent: i32, pos: (i32, i32), size: (i32, i32)) -> i32 {
    let mode = g.init_mode;
    let (depth, stencil, accum) = buffer_bits(mode);
    if !crate::osmesa::available() {
        drop_and_fatal("the GL library loaded has no OSMesa API (OSMesaCreateContextExt); put Mesa's libOSMesa.so.8 or fixedgl first as libGL.so.1");
    }
    let Some(ctx) = Context::new(depth, stencil, accum) else {
        drop_and_fatal("OSMesaCreateContextExt failed");
    };
    let size = if parent == 0 { g.config.size.unwrap_or(size) } else { size };
    let id = g.next_window;
    g.next_window += 1;
    let w = Window {
        id,
        parent,
        children: Vec::new(),
        x: pos.0,
        y: pos.1,
        w: size.0.max(1),
        h: size.1.max(1),
        mode,
        title: title.to_string(),
        cursor: 0,
        fullscreen: false,
        shown: true,
        mapped: false,
        redisplay: true,
        reshape_pending: true,
        menus: [0; 3],
        cb: Callbacks::default(),
        user_data: 0,
        ctx: Some(ctx),
        buf: Vec::new(),
        buf_size: (0, 0),
    };
    g.windows.insert(id, w);
    if let Some(p) = g.window_mut(parent) {
        p.children.push(id);
    }
    g.current = id;
    bind(g, id);
    id
}

fn drop_and_fatal(msg: &str) -> ! {
    // Exits; the caller's borrow of the state dies with the process.
    eprintln!("freeglut (headless): {msg}");
    std::process::exit(1)
}

/// Makes the window's context current on its buffer (reallocated when the
/// window size changed).
pub fn bind(g: &mut Glut, id: i32) {
    let Some(w) = g.window_mut(id) else { return };
    if w.buf_size != (w.w, w.h) {
        w.buf = vec![0u8; (w.w.max(1) as usize) * (w.h.max(1) as usize) * 4];
        w.buf_size = (w.w, w.h);
    }
    let (ww, hh) = w.buf_size;
    if let Some(ctx) = &w.ctx {
        if !ctx.make_current(&mut w.buf, ww, hh) {
            messages::warning("OSMesaMakeCurrent failed");
        }
    }
}

/// Destroys a window and its sub-windows (their close callbacks are not
/// called here; see `api::destroy_window`).
pub fn remove(g: &mut Glut, id: i32) -> Vec<i32> {
    let mut gone = Vec::new();
    let mut stack = vec![id];
    while let Some(w) = stack.pop() {
        if let Some(win) = g.windows.remove(&w) {
            stack.extend(win.children.iter().copied());
            if let Some(p) = g.window_mut(win.parent) {
                p.children.retain(|&c| c != w);
            }
            gone.push(w);
        }
    }
    if gone.contains(&g.current) {
        g.current = 0;
    }
    gone
}

/// A frame of window `id` is finished: wait for the GL, and write it if the
/// current frame is one to keep. Rows are flipped (GL's first row is the
/// bottom); alpha is kept only for GLUT_ALPHA windows.
pub fn finish_frame(id: i32) {
    gl::finish();
    let job = state::with(|g| {
        let frame = g.frame;
        if !g.config.keeps(frame) || (g.in_main_loop && frame >= g.config.frames) {
            return None;
        }
        let program = g.program_name();
        let path = g.config.path_for(&program, id, frame);
        let w = g.window(id)?;
        let (ww, hh) = (w.buf_size.0.max(1) as usize, w.buf_size.1.max(1) as usize);
        let alpha = w.mode & modes::ALPHA != 0;
        let ch = if alpha { 4 } else { 3 };
        let mut out = Vec::with_capacity(ww * hh * ch);
        for row in (0..hh).rev() {
            for px in w.buf[row * ww * 4..(row + 1) * ww * 4].chunks_exact(4) {
                out.extend_from_slice(&px[..ch]);
            }
        }
        g.frames_written += 1;
        Some((path, out, ww as u32, hh as u32, alpha))
    });
    if let Some((path, data, w, h, alpha)) = job {
        let color = if alpha { image::ExtendedColorType::Rgba8 } else { image::ExtendedColorType::Rgb8 };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            let _ = std::fs::create_dir_all(dir);
        }
        if let Err(e) = image::save_buffer(&path, &data, w, h, color) {
            messages::warning(&format!("cannot write {}: {e}", path.display()));
        }
    }
}
