//! GLUT's state: windows, menus, callbacks, timers and the virtual clock.
//!
//! GLUT is single-threaded by contract; the state lives in one thread-local
//! `RefCell`. A user callback may call back into GLUT, so no borrow is ever
//! held while one runs: code copies the callback out with [`with`], drops the
//! borrow, then calls it.

use crate::config::Config;
use crate::osmesa::Context;
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::ffi::{c_int, c_uchar};

pub type VoidFn = extern "C" fn();
pub type IntFn = extern "C" fn(c_int);
pub type Int2Fn = extern "C" fn(c_int, c_int);
pub type Int3Fn = extern "C" fn(c_int, c_int, c_int);
pub type Int4Fn = extern "C" fn(c_int, c_int, c_int, c_int);
pub type KeyFn = extern "C" fn(c_uchar, c_int, c_int);

#[derive(Default, Clone, Copy)]
pub struct Callbacks {
    pub display: Option<VoidFn>,
    pub reshape: Option<Int2Fn>,
    pub keyboard: Option<KeyFn>,
    pub keyboard_up: Option<KeyFn>,
    pub special: Option<Int3Fn>,
    pub special_up: Option<Int3Fn>,
    pub mouse: Option<Int4Fn>,
    pub motion: Option<Int2Fn>,
    pub passive: Option<Int2Fn>,
    pub wheel: Option<Int4Fn>,
    pub visibility: Option<IntFn>,
    pub window_status: Option<IntFn>,
    pub entry: Option<IntFn>,
    pub close: Option<VoidFn>,
    pub overlay_display: Option<VoidFn>,
    pub position: Option<Int2Fn>,
}

pub struct Window {
    pub id: i32,
    pub parent: i32,
    pub children: Vec<i32>,
    pub x: i32,
    pub y: i32,
    pub w: i32,
    pub h: i32,
    pub mode: u32,
    pub title: String,
    pub cursor: i32,
    pub fullscreen: bool,
    pub shown: bool,
    /// Visibility/window-status callbacks have seen the window appear.
    pub mapped: bool,
    pub redisplay: bool,
    pub reshape_pending: bool,
    pub menus: [i32; 3],
    pub cb: Callbacks,
    pub user_data: usize,
    // Declared before `buf`: the context is destroyed before its buffer is freed.
    pub ctx: Option<Context>,
    pub buf: Vec<u8>,
    pub buf_size: (i32, i32),
}

pub struct MenuEntry {
    pub label: String,
    pub value: i32,
    pub submenu: bool,
}

pub struct Menu {
    pub callback: Option<IntFn>,
    pub entries: Vec<MenuEntry>,
    pub user_data: usize,
    pub destroy: Option<VoidFn>,
}

pub struct Timer {
    pub due_ms: f64,
    pub seq: u64,
    pub cb: IntFn,
    pub value: c_int,
}

pub const ACTION_EXIT: i32 = 0;

pub struct Glut {
    pub initialised: bool,
    /// Program name for messages and the default output file (argv[0]'s base name).
    pub program: Option<String>,
    pub init_mode: u32,
    pub init_size: (i32, i32),
    pub init_pos: (i32, i32),
    pub windows: BTreeMap<i32, Window>,
    pub current: i32,
    pub next_window: i32,
    pub menus: BTreeMap<i32, Menu>,
    pub current_menu: i32,
    pub next_menu: i32,
    pub idle: Option<VoidFn>,
    pub menu_status: Option<Int3Fn>,
    pub menu_state: Option<IntFn>,
    pub timers: Vec<Timer>,
    pub timer_seq: u64,
    /// Virtual time of the current frame, in ms.
    pub now_ms: f64,
    /// Frame (main-loop tick) being run, 0-based.
    pub frame: u64,
    pub next_event: usize,
    pub in_main_loop: bool,
    pub leave: bool,
    pub action_on_close: i32,
    /// Modifiers reported by glutGetModifiers; `None` outside input callbacks.
    pub modifiers: Option<i32>,
    pub script_modifiers: i32,
    pub mouse: (i32, i32),
    pub config: Config,
    pub colormap: BTreeMap<(i32, i32), [f32; 3]>,
    pub options: BTreeMap<u32, i32>,
    pub frames_written: u64,
}

impl Glut {
    pub fn new(config: Config) -> Glut {
        Glut {
            initialised: false,
            program: None,
            init_mode: 0,
            init_size: (300, 300),
            init_pos: (-1, -1),
            windows: BTreeMap::new(),
            current: 0,
            next_window: 1,
            menus: BTreeMap::new(),
            current_menu: 0,
            next_menu: 1,
            idle: None,
            menu_status: None,
            menu_state: None,
            timers: Vec::new(),
            timer_seq: 0,
            now_ms: 0.0,
            frame: 0,
            next_event: 0,
            in_main_loop: false,
            leave: false,
            action_on_close: ACTION_EXIT,
            modifiers: None,
            script_modifiers: 0,
            mouse: (0, 0),
            config,
            colormap: BTreeMap::new(),
            options: BTreeMap::new(),
            frames_written: 0,
        }
    }

    pub fn window(&self, id: i32) -> Option<&Window> {
        self.windows.get(&id)
    }

    pub fn window_mut(&mut self, id: i32) -> Option<&mut Window> {
        self.windows.get_mut(&id)
    }

    pub fn current_window(&self) -> Option<&Window> {
        self.window(self.current)
    }

    pub fn current_window_mut(&mut self) -> Option<&mut Window> {
        let id = self.current;
        self.window_mut(id)
    }

    pub fn program_name(&self) -> String {
        self.program.clone().unwrap_or_else(|| "glut".to_string())
    }
}

thread_local! {
    // ManuallyDrop: no thread-exit destructor, so a program that calls exit()
    // inside a callback does not tear contexts down behind the GL's back.
    static STATE: std::mem::ManuallyDrop<RefCell<Option<Glut>>> =
        const { std::mem::ManuallyDrop::new(RefCell::new(None)) };
}

/// Runs `f` on the state (created on first use). Must not call user code.
pub fn with<R>(f: impl FnOnce(&mut Glut) -> R) -> R {
    STATE.with(|s| {
        let mut s = s.borrow_mut();
        let g = s.get_or_insert_with(|| Glut::new(crate::config::Config::from_env().unwrap_or_else(|e| {
            crate::messages::fatal_raw(&e);
        })));
        f(g)
    })
}

/// Drops every window and menu (contexts destroyed) and forgets glutInit,
/// as freeglut's deinitialisation does.
pub fn reset() {
    STATE.with(|s| {
        let mut s = s.borrow_mut();
        if let Some(g) = s.take() {
            let config = g.config.clone();
            drop(g);
            *s = Some(Glut::new(config));
        }
    });
}

/// The program name, if glutInit set one; safe to call while the state is borrowed.
pub fn try_program() -> Option<String> {
    STATE.with(|s| s.try_borrow().ok().and_then(|s| s.as_ref().and_then(|g| g.program.clone())))
}
