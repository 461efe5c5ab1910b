//! GLUT's behaviour, in safe Rust; `ffi` only converts arguments and guards panics.

use crate::events::Event;
use crate::messages::{self, fatal, no_window, not_initialised, warning};
use crate::state::{self, Callbacks, Glut, Menu, MenuEntry, Timer, VoidFn};
use crate::{gl, modes, window};

// ---- guards -------------------------------------------------------------

pub fn require_init(function: &str) {
    if !state::with(|g| g.initialised) {
        not_initialised(function);
    }
}

pub fn require_window(function: &str) -> i32 {
    require_init(function);
    let id = state::with(|g| if g.current_window().is_some() { g.current } else { 0 });
    if id == 0 {
        no_window(function);
    }
    id
}

// ---- initialisation -----------------------------------------------------

/// X options glutInit consumes, and whether each takes a value.
const X_OPTIONS: [(&str, bool); 7] = [
    ("-display", true),
    ("-geometry", true),
    ("-iconic", false),
    ("-indirect", false),
    ("-direct", false),
    ("-gldebug", false),
    ("-sync", false),
];

/// glutInit: records the program name, consumes the X options, returns the
/// arguments left for the program.
pub fn init(args: Vec<String>) -> Vec<String> {
    if state::with(|g| g.initialised) {
        fatal("illegal glutInit() reinitialization attempt");
    }
    let mut rest = Vec::with_capacity(args.len());
    let mut geometry = None;
    let mut i = 0;
    while i < args.len() {
        let a = &args[i];
        match X_OPTIONS.iter().find(|(name, _)| name == a) {
            Some((name, takes_value)) if i > 0 => {
                if *takes_value {
                    let Some(v) = args.get(i + 1) else {
                        fatal(&format!("{name} parameter must be followed by {}", if *name == "-display" { "display name" } else { "geometry parameter" }));
                    };
                    if *name == "-geometry" {
                        geometry = Some(v.clone());
                    }
                    i += 1;
                }
            }
            _ => rest.push(a.clone()),
        }
        i += 1;
    }
    state::with(|g| {
        g.program = Some(args.first().cloned().unwrap_or_else(|| "glut".into()));
        g.initialised = true;
        g.now_ms = 0.0;
        if let Some(geo) = geometry.as_deref().and_then(parse_geometry) {
            if let Some(size) = geo.0 {
                g.init_size = size;
            }
            if let Some(pos) = geo.1 {
                g.init_pos = pos;
            }
        }
    });
    rest
}

/// X geometry `WxH+X+Y` (every part optional).
pub fn parse_geometry(s: &str) -> Option<(Option<(i32, i32)>, Option<(i32, i32)>)> {
    let (size_part, pos_part) = match s.find(['+', '-']) {
        Some(i) => (&s[..i], &s[i..]),
        None => (s, ""),
    };
    let size = if size_part.is_empty() { None } else { crate::config::parse_size(size_part) };
    let pos = if pos_part.is_empty() {
        None
    } else {
        let split = pos_part[1..].find(['+', '-'])? + 1;
        Some((pos_part[..split].parse().ok()?, pos_part[split..].parse().ok()?))
    };
    Some((size, pos))
}

pub fn init_display_mode(mode: u32) {
    state::with(|g| g.init_mode = mode);
}

pub fn init_window_size(w: i32, h: i32) {
    state::with(|g| {
        if w > 0 && h > 0 {
            g.init_size = (w, h);
        }
    });
}

pub fn init_window_position(x: i32, y: i32) {
    state::with(|g| g.init_pos = (x, y));
}

// ---- windows --------------------------------------------------------------

pub fn create_window(title: &str) -> i32 {
    require_init("glutCreateWindow");
    state::with(|g| {
        let (pos, size) = (g.init_pos, g.init_size);
        window::create(g, title, 0, pos, size)
    })
}

pub fn create_sub_window(parent: i32, x: i32, y: i32, w: i32, h: i32) -> i32 {
    require_init("glutCreateSubWindow");
    if !state::with(|g| g.window(parent).is_some()) {
        fatal(&format!(" ERROR:  Function <glutCreateSubWindow> called with invalid parent window {parent}."));
    }
    state::with(|g| {
        let mode = g.init_mode;
        let saved = std::mem::replace(&mut g.init_mode, mode);
        let id = window::create(g, "", parent, (x, y), (w.max(1), h.max(1)));
        g.init_mode = saved;
        id
    })
}

/// Destroys a window and its sub-windows, calling their close callbacks first.
pub fn destroy_window(id: i32) {
    require_init("glutDestroyWindow");
    let mut order = Vec::new();
    state::with(|g| collect_tree(g, id, &mut order));
    for w in order.iter().rev() {
        let cb = state::with(|g| g.window(*w).and_then(|w| w.cb.close));
        if let Some(f) = cb {
            with_window(*w, f);
        }
    }
    state::with(|g| {
        window::remove(g, id);
    });
}

fn collect_tree(g: &Glut, id: i32, out: &mut Vec<i32>) {
    if let Some(w) = g.window(id) {
        out.push(id);
        for c in &w.children {
            collect_tree(g, *c, out);
        }
    }
}

pub fn set_window(id: i32) {
    require_init("glutSetWindow");
    let ok = state::with(|g| {
        if g.window(id).is_none() {
            return false;
        }
        g.current = id;
        window::bind(g, id);
        true
    });
    if !ok {
        fatal(&format!(" ERROR:  Function <glutSetWindow> called with invalid window ID {id}."));
    }
}

pub fn get_window() -> i32 {
    require_init("glutGetWindow");
    state::with(|g| if g.current_window().is_some() { g.current } else { 0 })
}

/// Applies `f` to the current window (exits like freeglut without one).
pub fn on_window(function: &str, f: impl FnOnce(&mut state::Window)) {
    require_window(function);
    state::with(|g| {
        if let Some(w) = g.current_window_mut() {
            f(w)
        }
    });
}

pub fn set_callbacks(function: &str, f: impl FnOnce(&mut Callbacks)) {
    on_window(function, |w| f(&mut w.cb));
}

pub fn reshape_window(function: &str, w: i32, h: i32) {
    on_window(function, |win| {
        if (win.w, win.h) != (w.max(1), h.max(1)) {
            win.w = w.max(1);
            win.h = h.max(1);
            win.reshape_pending = true;
            win.redisplay = true;
        }
        win.fullscreen = false;
    });
}

pub fn full_screen() {
    let (sw, sh) = SCREEN;
    on_window("glutFullScreen", |win| {
        if win.parent == 0 {
            win.x = 0;
            win.y = 0;
            if (win.w, win.h) != (sw, sh) {
                win.w = sw;
                win.h = sh;
                win.reshape_pending = true;
                win.redisplay = true;
            }
            win.fullscreen = true;
        }
    });
}

pub fn post_redisplay(function: &str, id: Option<i32>) {
    require_init(function);
    let target = id.unwrap_or_else(|| require_window(function));
    let ok = state::with(|g| g.window_mut(target).map(|w| w.redisplay = true).is_some());
    if !ok {
        fatal(&format!(" ERROR:  Function <{function}> called with invalid window ID {target}."));
    }
}

pub fn swap_buffers() {
    let id = require_window("glutSwapBuffers");
    let double = state::with(|g| g.window(id).is_some_and(|w| w.mode & modes::DOUBLE != 0));
    if double {
        window::finish_frame(id);
    } else {
        gl::finish();
    }
}

// ---- the main loop -----------------------------------------------------------

/// Virtual screen size reported to programs (Xvfb's default screen).
pub const SCREEN: (i32, i32) = (1280, 1024);

fn with_window(id: i32, f: VoidFn) {
    let exists = state::with(|g| {
        if g.window(id).is_none() {
            return false;
        }
        g.current = id;
        window::bind(g, id);
        true
    });
    if exists {
        f();
    }
}

fn deliver(ev: Event) {
    let Some(id) = state::with(|g| g.windows.keys().find(|k| g.window(**k).is_some_and(|w| w.parent == 0)).copied()) else {
        return;
    };
    let (cb, menus, (mx, my), mods) = state::with(|g| {
        let w = g.window(id).expect("window exists");
        (w.cb, w.menus, g.mouse, g.script_modifiers)
    });
    let bind = || {
        state::with(|g| {
            g.current = id;
            window::bind(g, id);
        })
    };
    let input = |f: &dyn Fn()| {
        bind();
        state::with(|g| g.modifiers = Some(mods));
        f();
        state::with(|g| g.modifiers = None);
    };
    match ev {
        Event::Key { key, down, up } => {
            if down {
                if let Some(f) = cb.keyboard {
                    input(&|| f(key, mx, my));
                }
            }
            if up {
                if let Some(f) = state::with(|g| g.window(id).and_then(|w| w.cb.keyboard_up)) {
                    input(&|| f(key, mx, my));
                }
            }
        }
        Event::Special { key, down, up } => {
            if down {
                if let Some(f) = cb.special {
                    input(&|| f(key, mx, my));
                }
            }
            if up {
                if let Some(f) = state::with(|g| g.window(id).and_then(|w| w.cb.special_up)) {
                    input(&|| f(key, mx, my));
                }
            }
        }
        Event::Mouse { button, down, x, y } => {
            state::with(|g| g.mouse = (x, y));
            let state_v = if down { 0 } else { 1 };
            if (3..=6).contains(&button) && cb.wheel.is_some() {
                if down {
                    let f = cb.wheel.expect("checked");
                    let dir = if button % 2 == 1 { 1 } else { -1 };
                    input(&|| f((button - 3) / 2, dir, x, y));
                }
            } else if let Some(f) = cb.mouse {
                input(&|| f(button, state_v, x, y));
            }
        }
        Event::Motion { x, y, active } => {
            state::with(|g| g.mouse = (x, y));
            let f = if active { cb.motion } else { cb.passive };
            if let Some(f) = f {
                bind();
                f(x, y);
            }
        }
        Event::Modifiers(m) => state::with(|g| g.script_modifiers = m),
        Event::Menu { button, item } => {
            let b = button.clamp(0, 2) as usize;
            let pick = state::with(|g| {
                let m = g.menus.get(&menus[b])?;
                let e = m.entries.get(item - 1)?;
                (!e.submenu).then_some((m.callback, e.value, menus[b]))
            });
            match pick {
                Some((Some(f), value, menu)) => {
                    let (status, st) = state::with(|g| (g.menu_status, g.menu_state));
                    bind();
                    if let Some(s) = status {
                        s(1, mx, my);
                    } else if let Some(s) = st {
                        s(1);
                    }
                    state::with(|g| g.current_menu = menu);
                    f(value);
                    if let Some(s) = status {
                        s(0, mx, my);
                    } else if let Some(s) = st {
                        s(0);
                    }
                }
                _ => warning(&format!("scripted menu event: no entry {item} on the menu of button {button}")),
            }
        }
        Event::Reshape { w, h } => state::with(|g| {
            if let Some(win) = g.window_mut(id) {
                win.w = w;
                win.h = h;
                win.reshape_pending = true;
                win.redisplay = true;
            }
        }),
        Event::Close => {
            let action = state::with(|g| g.action_on_close);
            destroy_window(id);
            if action == state::ACTION_EXIT {
                std::process::exit(0);
            }
            if state::with(|g| g.windows.is_empty()) {
                state::with(|g| g.leave = true);
            }
        }
    }
}

/// One main-loop tick: scripted events, due timers, pending reshapes and
/// displays, then the idle callback. Time advances by one frame afterwards.
pub fn tick() {
    let frame = state::with(|g| {
        g.now_ms = g.frame as f64 * g.config.frame_ms;
        g.frame
    });
    // 1. Scripted input for this frame.
    loop {
        let ev = state::with(|g| {
            let s = g.config.events.get(g.next_event)?;
            if s.frame > frame {
                return None;
            }
            g.next_event += 1;
            Some(s.event.clone())
        });
        match ev {
            Some(e) => deliver(e),
            None => break,
        }
        if state::with(|g| g.leave) {
            return;
        }
    }
    // 2. Timers due by now, earliest first (new ones wait for the next tick).
    let due = state::with(|g| {
        let now = g.now_ms;
        let (mut due, keep): (Vec<Timer>, Vec<Timer>) = g.timers.drain(..).partition(|t| t.due_ms <= now + 1e-9);
        g.timers = keep;
        due.sort_by(|a, b| a.due_ms.total_cmp(&b.due_ms).then(a.seq.cmp(&b.seq)));
        due
    });
    for t in due {
        (t.cb)(t.value);
        if state::with(|g| g.leave) {
            return;
        }
    }
    // 3. Reshape and display work, window by window.
    let ids: Vec<i32> = state::with(|g| g.windows.keys().copied().collect());
    for id in ids {
        let work = state::with(|g| {
            let w = g.window_mut(id)?;
            let reshape = std::mem::take(&mut w.reshape_pending);
            let display = w.shown && std::mem::take(&mut w.redisplay);
            Some((reshape, display, w.cb, (w.w, w.h), w.mode))
        });
        let Some((reshape, display, cb, (w, h), mode)) = work else { continue };
        if reshape {
            state::with(|g| {
                g.current = id;
                window::bind(g, id);
            });
            match cb.reshape {
                Some(f) => f(w, h),
                None => gl::viewport(0, 0, w, h),
            }
        }
        let first_map = state::with(|g| g.window_mut(id).is_some_and(|w| w.shown && !std::mem::replace(&mut w.mapped, true)));
        if first_map {
            if let Some(f) = cb.window_status {
                state::with(|g| { g.current = id; window::bind(g, id); });
                f(crate::enums::FULLY_RETAINED);
            }
            if let Some(f) = cb.visibility {
                state::with(|g| { g.current = id; window::bind(g, id); });
                f(crate::enums::VISIBLE);
            }
        }
        if display {
            let Some(f) = state::with(|g| g.window(id).and_then(|w| w.cb.display)) else {
                fatal(&format!("ERROR:  No display callback registered for window {id}\n"));
            };
            with_window(id, f);
            if mode & modes::DOUBLE == 0 && state::with(|g| g.window(id).is_some()) {
                window::finish_frame(id);
            }
        }
        if state::with(|g| g.leave) {
            return;
        }
    }
    // 4. Idle.
    if let Some(f) = state::with(|g| g.idle) {
        f();
    }
}

fn check_windows_have_display() {
    let missing = state::with(|g| g.windows.values().find(|w| w.cb.display.is_none()).map(|w| w.id));
    if let Some(id) = missing {
        fatal(&format!("ERROR:  No display callback registered for window {id}\n"));
    }
}

pub fn main_loop() {
    require_init("glutMainLoop");
    if state::with(|g| g.windows.is_empty()) {
        fatal(" ERROR:  glutMainLoop called with no windows created.");
    }
    check_windows_have_display();
    state::with(|g| {
        g.in_main_loop = true;
        g.leave = false;
    });
    loop {
        tick();
        let stop = state::with(|g| {
            g.frame += 1;
            g.leave || g.frame >= g.config.frames || g.windows.is_empty()
        });
        if stop {
            break;
        }
    }
    end_main_loop();
}

/// freeglut's glutMainLoopEvent: one tick. A program that drives its own loop
/// is stopped after the configured number of frames, as if its windows had
/// been closed.
pub fn main_loop_event() {
    require_init("glutMainLoopEvent");
    check_windows_have_display();
    tick();
    let done = state::with(|g| {
        g.frame += 1;
        g.frame >= g.config.frames
    });
    if done {
        end_main_loop();
    }
}

/// The end of a run: each window's close callback, the windows destroyed,
/// GLUT deinitialised; then exit(0) unless GLUT_ACTION_ON_WINDOW_CLOSE says
/// glutMainLoop returns.
fn end_main_loop() {
    let action = state::with(|g| g.action_on_close);
    let roots: Vec<i32> = state::with(|g| g.windows.values().filter(|w| w.parent == 0).map(|w| w.id).collect());
    for id in roots {
        if state::with(|g| g.window(id).is_some()) {
            destroy_window(id);
        }
    }
    state::reset();
    if action == state::ACTION_EXIT {
        std::process::exit(0);
    }
}

pub fn leave_main_loop() {
    require_init("glutLeaveMainLoop");
    state::with(|g| g.leave = true);
}

pub fn timer(ms: u32, cb: crate::state::IntFn, value: i32) {
    require_init("glutTimerFunc");
    state::with(|g| {
        g.timer_seq += 1;
        let due = g.now_ms + ms as f64;
        g.timers.push(Timer { due_ms: due, seq: g.timer_seq, cb, value });
    });
}

// ---- queries --------------------------------------------------------------

pub fn get(what: u32) -> i32 {
    use crate::enums::*;
    if what == INIT_STATE {
        return state::with(|g| g.initialised) as i32;
    }
    require_init("glutGet");
    let v = state::with(|g| {
        let win = g.current_window();
        let mode = win.map_or(g.init_mode, |w| w.mode);
        let (depth, stencil, accum) = window::buffer_bits(mode);
        let alpha = if mode & modes::ALPHA != 0 { 8 } else { 0 };
        Some(match what {
            WINDOW_X => win.map_or(0, |w| w.x),
            WINDOW_Y => win.map_or(0, |w| w.y),
            WINDOW_WIDTH => win.map_or(0, |w| w.w),
            WINDOW_HEIGHT => win.map_or(0, |w| w.h),
            WINDOW_BUFFER_SIZE => 24 + alpha,
            WINDOW_STENCIL_SIZE => stencil,
            WINDOW_DEPTH_SIZE => depth,
            WINDOW_RED_SIZE | WINDOW_GREEN_SIZE | WINDOW_BLUE_SIZE => 8,
            WINDOW_ALPHA_SIZE => alpha,
            WINDOW_ACCUM_RED_SIZE | WINDOW_ACCUM_GREEN_SIZE | WINDOW_ACCUM_BLUE_SIZE => accum,
            WINDOW_ACCUM_ALPHA_SIZE => if alpha > 0 { accum } else { 0 },
            WINDOW_DOUBLEBUFFER => (mode & modes::DOUBLE != 0) as i32,
            WINDOW_RGBA => (mode & modes::INDEX == 0) as i32,
            WINDOW_PARENT => win.map_or(0, |w| w.parent),
            WINDOW_NUM_CHILDREN => win.map_or(0, |w| w.children.len() as i32),
            WINDOW_COLORMAP_SIZE | WINDOW_NUM_SAMPLES | WINDOW_STEREO | WINDOW_SRGB => 0,
            WINDOW_CURSOR => win.map_or(0, |w| w.cursor),
            WINDOW_FORMAT_ID => 0,
            SCREEN_WIDTH => SCREEN.0,
            SCREEN_HEIGHT => SCREEN.1,
            SCREEN_WIDTH_MM => 325,
            SCREEN_HEIGHT_MM => 260,
            MENU_NUM_ITEMS => g.menus.get(&g.current_menu).map_or(0, |m| m.entries.len() as i32),
            DISPLAY_MODE_POSSIBLE => 1,
            INIT_WINDOW_X => g.init_pos.0,
            INIT_WINDOW_Y => g.init_pos.1,
            INIT_WINDOW_WIDTH => g.init_size.0,
            INIT_WINDOW_HEIGHT => g.init_size.1,
            INIT_DISPLAY_MODE => g.init_mode as i32,
            ELAPSED_TIME => g.now_ms as i32,
            WINDOW_BORDER_WIDTH | WINDOW_HEADER_HEIGHT => 0,
            VERSION => 30400,
            ACTION_ON_WINDOW_CLOSE => g.action_on_close,
            RENDERING_CONTEXT => 0,
            DIRECT_RENDERING => 1,
            FULL_SCREEN => win.is_some_and(|w| w.fullscreen) as i32,
            _ => return g.options.get(&what).copied().or(match what {
                INIT_MAJOR_VERSION => Some(1),
                INIT_MINOR_VERSION | INIT_FLAGS | INIT_PROFILE => Some(0),
                ALLOW_NEGATIVE_WINDOW_POSITION | SKIP_STALE_MOTION_EVENTS => Some(0),
                GEOMETRY_VISUALIZE_NORMALS | STROKE_FONT_DRAW_JOIN_DOTS => Some(0),
                _ => None,
            }),
        })
    });
    v.unwrap_or_else(|| {
        warning(&format!("glutGet(): missing enum handle {what}"));
        -1
    })
}

pub fn set_option(what: u32, value: i32) {
    require_init("glutSetOption");
    state::with(|g| match what {
        crate::enums::ACTION_ON_WINDOW_CLOSE => g.action_on_close = value,
        crate::enums::INIT_WINDOW_X => g.init_pos.0 = value,
        crate::enums::INIT_WINDOW_Y => g.init_pos.1 = value,
        crate::enums::INIT_WINDOW_WIDTH => g.init_size.0 = value,
        crate::enums::INIT_WINDOW_HEIGHT => g.init_size.1 = value,
        crate::enums::INIT_DISPLAY_MODE => g.init_mode = value as u32,
        _ => {
            g.options.insert(what, value);
        }
    });
}

pub fn device_get(what: u32) -> i32 {
    use crate::enums::*;
    require_init("glutDeviceGet");
    match what {
        HAS_KEYBOARD | HAS_MOUSE => 1,
        NUM_MOUSE_BUTTONS => 3,
        DEVICE_IGNORE_KEY_REPEAT => state::with(|g| g.options.get(&what).copied().unwrap_or(0)),
        DEVICE_KEY_REPEAT => 2,
        HAS_SPACEBALL | HAS_DIAL_AND_BUTTON_BOX | HAS_TABLET | NUM_SPACEBALL_BUTTONS | NUM_BUTTON_BOX_BUTTONS
        | NUM_DIALS | NUM_TABLET_BUTTONS | HAS_JOYSTICK | OWNS_JOYSTICK | JOYSTICK_BUTTONS | JOYSTICK_AXES
        | JOYSTICK_POLL_RATE => 0,
        _ => {
            warning(&format!("glutDeviceGet(): missing enum handle {what}"));
            -1
        }
    }
}

pub fn layer_get(what: u32) -> i32 {
    use crate::enums::*;
    require_init("glutLayerGet");
    match what {
        OVERLAY_POSSIBLE | HAS_OVERLAY | NORMAL_DAMAGED => 0,
        LAYER_IN_USE => 0,
        TRANSPARENT_INDEX | OVERLAY_DAMAGED => -1,
        _ => {
            warning(&format!("glutLayerGet(): missing enum handle {what}"));
            -1
        }
    }
}

pub fn get_modifiers() -> i32 {
    require_init("glutGetModifiers");
    match state::with(|g| g.modifiers) {
        Some(m) => m,
        None => {
            warning("glutGetModifiers() called outside an input callback");
            0
        }
    }
}

pub fn extension_supported(name: &str) -> bool {
    require_window("glutExtensionSupported");
    if name.is_empty() || name.contains(' ') {
        return false;
    }
    gl::get_string(gl::EXTENSIONS).split_ascii_whitespace().any(|e| e == name)
}

// ---- menus -------------------------------------------------------------------

pub fn create_menu(cb: Option<crate::state::IntFn>) -> i32 {
    require_init("glutCreateMenu");
    state::with(|g| {
        let id = g.next_menu;
        g.next_menu += 1;
        g.menus.insert(id, Menu { callback: cb, entries: Vec::new(), user_data: 0, destroy: None });
        g.current_menu = id;
        id
    })
}

fn require_menu(function: &str) -> i32 {
    require_init(function);
    let id = state::with(|g| if g.menus.contains_key(&g.current_menu) { g.current_menu } else { 0 });
    if id == 0 {
        fatal(&format!(" ERROR:  Function <{function}> called with no current menu defined."));
    }
    id
}

pub fn destroy_menu(id: i32) {
    require_init("glutDestroyMenu");
    let destroy = state::with(|g| g.menus.get(&id).and_then(|m| m.destroy));
    if let Some(f) = destroy {
        let saved = state::with(|g| std::mem::replace(&mut g.current_menu, id));
        f();
        state::with(|g| g.current_menu = saved);
    }
    state::with(|g| {
        g.menus.remove(&id);
        for w in g.windows.values_mut() {
            for m in w.menus.iter_mut().filter(|m| **m == id) {
                *m = 0;
            }
        }
        if g.current_menu == id {
            g.current_menu = 0;
        }
    });
}

pub fn set_menu(id: i32) {
    require_init("glutSetMenu");
    state::with(|g| {
        if g.menus.contains_key(&id) {
            g.current_menu = id;
        }
    });
}

pub fn get_menu() -> i32 {
    require_init("glutGetMenu");
    state::with(|g| if g.menus.contains_key(&g.current_menu) { g.current_menu } else { 0 })
}

pub fn with_menu(function: &str, f: impl FnOnce(&mut Menu, &Glut) -> Result<(), String>) {
    let id = require_menu(function);
    let r = state::with(|g| {
        let mut m = g.menus.remove(&id).expect("menu checked");
        let r = f(&mut m, g);
        g.menus.insert(id, m);
        r
    });
    if let Err(e) = r {
        warning(&e);
    }
}

pub fn add_entry(function: &str, label: &str, value: i32, submenu: bool) {
    with_menu(function, |m, g| {
        if submenu && !g.menus.contains_key(&value) {
            return Err(format!("{function}: no such menu {value}"));
        }
        m.entries.push(MenuEntry { label: label.to_string(), value, submenu });
        Ok(())
    });
}

pub fn change_entry(function: &str, item: i32, label: &str, value: i32, submenu: bool) {
    with_menu(function, |m, _| {
        let e = usize::try_from(item - 1).ok().and_then(|i| m.entries.get_mut(i)).ok_or_else(|| format!("{function}: no item {item}"))?;
        *e = MenuEntry { label: label.to_string(), value, submenu };
        Ok(())
    });
}

pub fn remove_item(item: i32) {
    with_menu("glutRemoveMenuItem", |m, _| {
        let i = usize::try_from(item - 1).ok().filter(|i| *i < m.entries.len()).ok_or_else(|| format!("glutRemoveMenuItem: no item {item}"))?;
        m.entries.remove(i);
        Ok(())
    });
}

pub fn attach_menu(button: i32, attach: bool) {
    let function = if attach { "glutAttachMenu" } else { "glutDetachMenu" };
    let menu = require_menu(function);
    require_window(function);
    if !(0..3).contains(&button) {
        return;
    }
    state::with(|g| {
        if let Some(w) = g.current_window_mut() {
            w.menus[button as usize] = if attach { menu } else { 0 };
        }
    });
}

/// Menu labels, for tests and glutGet-style introspection.
pub fn menu_labels(id: i32) -> Vec<String> {
    state::with(|g| g.menus.get(&id).map(|m| m.entries.iter().map(|e| e.label.clone()).collect()).unwrap_or_default())
}

// ---- colour map (stored; an RGBA window has none to apply it to) ----------

pub fn set_color(index: i32, rgb: [f32; 3]) {
    let id = require_window("glutSetColor");
    state::with(|g| g.colormap.insert((id, index), rgb.map(|c| c.clamp(0.0, 1.0))));
}

pub fn get_color(index: i32, component: i32) -> f32 {
    let id = require_window("glutGetColor");
    if !(0..3).contains(&component) {
        return -1.0;
    }
    state::with(|g| g.colormap.get(&(id, index)).map_or(-1.0, |c| c[component as usize]))
}

pub fn copy_colormap(from: i32) {
    let id = require_window("glutCopyColormap");
    state::with(|g| {
        let entries: Vec<_> = g.colormap.iter().filter(|((w, _), _)| *w == from).map(|((_, i), c)| (*i, *c)).collect();
        for (i, c) in entries {
            g.colormap.insert((id, i), c);
        }
    });
}

pub fn warn(msg: &str) {
    messages::warning(msg);
}
