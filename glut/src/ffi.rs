//! The exported GLUT C ABI. Each function converts its arguments (pointers
//! through `cptr`) and calls into `api`, `fonts` or `shapes` under a panic
//! guard: no panic crosses into C.

#![allow(non_snake_case)]

use crate::state::{Int2Fn, Int3Fn, Int4Fn, IntFn, KeyFn, VoidFn};
use crate::{api, cptr, fonts, shapes};
use std::ffi::{c_char, c_double, c_float, c_int, c_uint, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

fn guard<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
        eprintln!("freeglut (headless): internal error (panic caught at the C boundary)");
        default
    })
}

macro_rules! export {
    ($( fn $name:ident ( $($arg:ident : $ty:ty),* ) $(-> $ret:ty = $def:expr)? => $body:expr; )*) => { $(
        #[no_mangle]
        pub extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            guard(export!(@def $($def)?), || $body)
        }
    )* };
    (@def) => { () };
    (@def $d:expr) => { $d };
}

/// Window callback setters: `name(field, type)`.
macro_rules! window_callbacks {
    ($( $name:ident => $field:ident : $ty:ty; )*) => { $(
        #[no_mangle]
        pub extern "C" fn $name(f: Option<$ty>) {
            guard((), || api::set_callbacks(stringify!($name), |cb| cb.$field = f))
        }
    )* };
}

window_callbacks! {
    glutReshapeFunc => reshape: Int2Fn;
    glutKeyboardFunc => keyboard: KeyFn;
    glutKeyboardUpFunc => keyboard_up: KeyFn;
    glutSpecialFunc => special: Int3Fn;
    glutSpecialUpFunc => special_up: Int3Fn;
    glutMouseFunc => mouse: Int4Fn;
    glutMotionFunc => motion: Int2Fn;
    glutPassiveMotionFunc => passive: Int2Fn;
    glutMouseWheelFunc => wheel: Int4Fn;
    glutVisibilityFunc => visibility: IntFn;
    glutWindowStatusFunc => window_status: IntFn;
    glutEntryFunc => entry: IntFn;
    glutCloseFunc => close: VoidFn;
    glutWMCloseFunc => close: VoidFn;
    glutOverlayDisplayFunc => overlay_display: VoidFn;
    glutPositionFunc => position: Int2Fn;
}

#[no_mangle]
pub extern "C" fn glutDisplayFunc(f: Option<VoidFn>) {
    guard((), || {
        if f.is_none() {
            crate::messages::fatal("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut 2.0.1+");
        }
        api::set_callbacks("glutDisplayFunc", |cb| cb.display = f)
    })
}

#[no_mangle]
pub extern "C" fn glutIdleFunc(f: Option<VoidFn>) {
    guard((), || {
        api::require_init("glutIdleFunc");
        crate::state::with(|g| g.idle = f)
    })
}

#[no_mangle]
pub extern "C" fn glutTimerFunc(ms: c_uint, f: Option<IntFn>, value: c_int) {
    guard((), || match f {
        Some(f) => api::timer(ms, f, value),
        None => api::require_init("glutTimerFunc"),
    })
}

#[no_mangle]
pub extern "C" fn glutMenuStatusFunc(f: Option<Int3Fn>) {
    guard((), || {
        api::require_init("glutMenuStatusFunc");
        crate::state::with(|g| g.menu_status = f)
    })
}

#[no_mangle]
pub extern "C" fn glutMenuStateFunc(f: Option<IntFn>) {
    guard((), || {
        api::require_init("glutMenuStateFunc");
        crate::state::with(|g| g.menu_state = f)
    })
}

#[no_mangle]
pub extern "C" fn glutMenuDestroyFunc(f: Option<VoidFn>) {
    guard((), || api::with_menu("glutMenuDestroyFunc", |m, _| {
        m.destroy = f;
        Ok(())
    }))
}

#[no_mangle]
pub extern "C" fn glutCreateMenu(f: Option<IntFn>) -> c_int {
    guard(0, || api::create_menu(f))
}

#[no_mangle]
pub extern "C" fn glutInit(argc: *mut c_int, argv: *mut *mut c_char) {
    guard((), || {
        let kept = api::init(cptr::args(argc, argv));
        cptr::set_args(argc, argv, &kept);
    })
}

/// Accepted and ignored: GLUT's input devices beyond keyboard and mouse.
#[no_mangle]
pub extern "C" fn glutSpaceballMotionFunc(_f: Option<Int3Fn>) {}
#[no_mangle]
pub extern "C" fn glutSpaceballRotateFunc(_f: Option<Int3Fn>) {}
#[no_mangle]
pub extern "C" fn glutSpaceballButtonFunc(_f: Option<Int2Fn>) {}
#[no_mangle]
pub extern "C" fn glutButtonBoxFunc(_f: Option<Int2Fn>) {}
#[no_mangle]
pub extern "C" fn glutDialsFunc(_f: Option<Int2Fn>) {}
#[no_mangle]
pub extern "C" fn glutTabletMotionFunc(_f: Option<Int2Fn>) {}
#[no_mangle]
pub extern "C" fn glutTabletButtonFunc(_f: Option<Int4Fn>) {}
#[no_mangle]
pub extern "C" fn glutJoystickFunc(_f: Option<extern "C" fn(c_uint, c_int, c_int, c_int)>, _poll: c_int) {}
#[no_mangle]
pub extern "C" fn glutAppStatusFunc(_f: Option<IntFn>) {}
#[no_mangle]
pub extern "C" fn glutInitErrorFunc(_f: *const c_void) {}
#[no_mangle]
pub extern "C" fn glutInitWarningFunc(_f: *const c_void) {}

export! {
    fn glutInitDisplayMode(mode: c_uint) => api::init_display_mode(mode);
    fn glutInitWindowSize(w: c_int, h: c_int) => api::init_window_size(w, h);
    fn glutInitWindowPosition(x: c_int, y: c_int) => api::init_window_position(x, y);
    fn glutInitDisplayString(_s: *const c_char) => ();
    fn glutInitContextVersion(_major: c_int, _minor: c_int) => ();
    fn glutInitContextFlags(_flags: c_int) => ();
    fn glutInitContextProfile(_profile: c_int) => ();

    fn glutCreateWindow(title: *const c_char) -> c_int = 0 => api::create_window(&cptr::string(title).unwrap_or_default());
    fn glutCreateSubWindow(parent: c_int, x: c_int, y: c_int, w: c_int, h: c_int) -> c_int = 0
        => api::create_sub_window(parent, x, y, w, h);
    fn glutDestroyWindow(id: c_int) => api::destroy_window(id);
    fn glutSetWindow(id: c_int) => api::set_window(id);
    fn glutGetWindow() -> c_int = 0 => api::get_window();
    fn glutSetWindowTitle(t: *const c_char) => api::on_window("glutSetWindowTitle", |w| w.title = cptr::string(t).unwrap_or_default());
    fn glutSetIconTitle(_t: *const c_char) => api::on_window("glutSetIconTitle", |_| ());
    fn glutReshapeWindow(w: c_int, h: c_int) => api::reshape_window("glutReshapeWindow", w, h);
    fn glutPositionWindow(x: c_int, y: c_int) => api::on_window("glutPositionWindow", |w| { w.x = x; w.y = y; w.fullscreen = false; });
    fn glutFullScreen() => api::full_screen();
    fn glutFullScreenToggle() => api::full_screen();
    fn glutLeaveFullScreen() => api::on_window("glutLeaveFullScreen", |w| w.fullscreen = false);
    fn glutShowWindow() => api::on_window("glutShowWindow", |w| { w.shown = true; w.redisplay = true; });
    fn glutHideWindow() => api::on_window("glutHideWindow", |w| w.shown = false);
    fn glutIconifyWindow() => api::on_window("glutIconifyWindow", |w| w.shown = false);
    fn glutPopWindow() => api::on_window("glutPopWindow", |_| ());
    fn glutPushWindow() => api::on_window("glutPushWindow", |_| ());
    fn glutSetCursor(c: c_int) => api::on_window("glutSetCursor", |w| w.cursor = c);
    fn glutWarpPointer(x: c_int, y: c_int) => { api::require_window("glutWarpPointer"); crate::state::with(|g| g.mouse = (x, y)) };
    fn glutSetWindowData(data: *mut c_void) => api::on_window("glutSetWindowData", |w| w.user_data = data as usize);
    fn glutGetWindowData() -> *mut c_void = std::ptr::null_mut() => {
        api::require_window("glutGetWindowData");
        crate::state::with(|g| g.current_window().map_or(0, |w| w.user_data)) as *mut c_void
    };

    fn glutPostRedisplay() => api::post_redisplay("glutPostRedisplay", None);
    fn glutPostWindowRedisplay(id: c_int) => api::post_redisplay("glutPostWindowRedisplay", Some(id));
    fn glutSwapBuffers() => api::swap_buffers();
    fn glutMainLoop() => api::main_loop();
    fn glutMainLoopEvent() => api::main_loop_event();
    fn glutLeaveMainLoop() => api::leave_main_loop();
    fn glutExit() => crate::state::reset();
    fn glutSetOption(what: c_uint, value: c_int) => api::set_option(what, value);

    fn glutGet(what: c_uint) -> c_int = -1 => api::get(what);
    fn glutDeviceGet(what: c_uint) -> c_int = -1 => api::device_get(what);
    fn glutLayerGet(what: c_uint) -> c_int = -1 => api::layer_get(what);
    fn glutGetModifiers() -> c_int = 0 => api::get_modifiers();
    fn glutExtensionSupported(name: *const c_char) -> c_int = 0
        => api::extension_supported(&cptr::string(name).unwrap_or_default()) as c_int;
    fn glutGetModeValues(_mode: c_uint, size: *mut c_int) -> *mut c_int = std::ptr::null_mut()
        => { cptr::write_int(size, 0); std::ptr::null_mut() };
    fn glutGetProcAddress(name: *const c_char) -> *mut c_void = std::ptr::null_mut() => {
        match cptr::string(name).and_then(|n| std::ffi::CString::new(n).ok()) {
            Some(n) => crate::gl::lookup(&n),
            None => std::ptr::null_mut(),
        }
    };
    fn glutIgnoreKeyRepeat(ignore: c_int) => api::set_option(crate::enums::DEVICE_IGNORE_KEY_REPEAT, ignore);
    fn glutSetKeyRepeat(_mode: c_int) => ();
    fn glutForceJoystickFunc() => ();
    fn glutReportErrors() => ();

    fn glutDestroyMenu(id: c_int) => api::destroy_menu(id);
    fn glutSetMenu(id: c_int) => api::set_menu(id);
    fn glutGetMenu() -> c_int = 0 => api::get_menu();
    fn glutAddMenuEntry(label: *const c_char, value: c_int)
        => api::add_entry("glutAddMenuEntry", &cptr::string(label).unwrap_or_default(), value, false);
    fn glutAddSubMenu(label: *const c_char, menu: c_int)
        => api::add_entry("glutAddSubMenu", &cptr::string(label).unwrap_or_default(), menu, true);
    fn glutChangeToMenuEntry(item: c_int, label: *const c_char, value: c_int)
        => api::change_entry("glutChangeToMenuEntry", item, &cptr::string(label).unwrap_or_default(), value, false);
    fn glutChangeToSubMenu(item: c_int, label: *const c_char, menu: c_int)
        => api::change_entry("glutChangeToSubMenu", item, &cptr::string(label).unwrap_or_default(), menu, true);
    fn glutRemoveMenuItem(item: c_int) => api::remove_item(item);
    fn glutAttachMenu(button: c_int) => api::attach_menu(button, true);
    fn glutDetachMenu(button: c_int) => api::attach_menu(button, false);
    fn glutSetMenuData(data: *mut c_void) => api::with_menu("glutSetMenuData", |m, _| { m.user_data = data as usize; Ok(()) });
    fn glutGetMenuData() -> *mut c_void = std::ptr::null_mut() => {
        api::require_init("glutGetMenuData");
        crate::state::with(|g| g.menus.get(&g.current_menu).map_or(0, |m| m.user_data)) as *mut c_void
    };
    fn glutSetMenuFont(_menu: c_int, _font: *mut c_void) => ();

    fn glutSetColor(index: c_int, r: c_float, g: c_float, b: c_float) => api::set_color(index, [r, g, b]);
    fn glutGetColor(index: c_int, component: c_int) -> c_float = -1.0 => api::get_color(index, component);
    fn glutCopyColormap(win: c_int) => api::copy_colormap(win);

    fn glutEstablishOverlay() => ();
    fn glutRemoveOverlay() => ();
    fn glutUseLayer(_layer: c_uint) => ();
    fn glutPostOverlayRedisplay() => ();
    fn glutPostWindowOverlayRedisplay(_w: c_int) => ();
    fn glutShowOverlay() => ();
    fn glutHideOverlay() => ();
    fn glutGameModeString(_s: *const c_char) => ();
    fn glutEnterGameMode() -> c_int = 0 => 0;
    fn glutLeaveGameMode() => ();
    fn glutGameModeGet(_what: c_uint) -> c_int = 0 => 0;
    fn glutVideoResizeGet(_what: c_uint) -> c_int = 0 => 0;
    fn glutSetupVideoResizing() => ();
    fn glutStopVideoResizing() => ();
    fn glutVideoResize(_x: c_int, _y: c_int, _w: c_int, _h: c_int) => ();
    fn glutVideoPan(_x: c_int, _y: c_int, _w: c_int, _h: c_int) => ();
}

// ---- fonts ---------------------------------------------------------------

fn bitmap_font(function: &str, font: *mut c_void) -> Option<&'static fonts::BitmapFont> {
    api::require_init(function);
    let f = fonts::bitmap_by_handle(font);
    if f.is_none() {
        api::warn(&format!("{function}: bitmap font 0x{:08x} not found. Make sure you're not passing a stroke font.\n", font as usize as u32));
    }
    f
}

fn stroke_font(function: &str, font: *mut c_void) -> Option<&'static fonts::StrokeFont> {
    api::require_init(function);
    let f = fonts::stroke_by_handle(font);
    if f.is_none() {
        api::warn(&format!("{function}: stroke font 0x{:08x} not found. Make sure you're not passing a bitmap font.\n", font as usize as u32));
    }
    f
}

export! {
    fn glutBitmapCharacter(font: *mut c_void, c: c_int) => {
        if let Some(f) = bitmap_font("glutBitmapCharacter", font) {
            if (1..256).contains(&c) { f.draw_char(c as u8) }
        }
    };
    fn glutBitmapString(font: *mut c_void, s: *const u8) => {
        if let Some(f) = bitmap_font("glutBitmapString", font) { f.draw_string(&cptr::bytes(s)) }
    };
    fn glutBitmapWidth(font: *mut c_void, c: c_int) -> c_int = 0 => {
        api::require_init("glutBitmapWidth");
        if !(1..256).contains(&c) { return 0; }
        bitmap_font("glutBitmapWidth", font).map_or(0, |f| f.width(c as u8))
    };
    fn glutBitmapLength(font: *mut c_void, s: *const u8) -> c_int = 0
        => bitmap_font("glutBitmapLength", font).map_or(0, |f| f.length(&cptr::bytes(s)));
    fn glutBitmapHeight(font: *mut c_void) -> c_int = 0 => bitmap_font("glutBitmapHeight", font).map_or(0, |f| f.height);
    fn glutStrokeCharacter(font: *mut c_void, c: c_int) => {
        if let Some(f) = stroke_font("glutStrokeCharacter", font) { f.draw_char(c) }
    };
    fn glutStrokeString(font: *mut c_void, s: *const u8) => {
        if let Some(f) = stroke_font("glutStrokeString", font) { f.draw_string(&cptr::bytes(s)) }
    };
    fn glutStrokeWidthf(font: *mut c_void, c: c_int) -> c_float = 0.0
        => stroke_font("glutStrokeWidth", font).map_or(0.0, |f| f.width(c));
    fn glutStrokeWidth(font: *mut c_void, c: c_int) -> c_int = 0
        => stroke_font("glutStrokeWidth", font).map_or(0, |f| (f.width(c) + 0.5) as c_int);
    fn glutStrokeLengthf(font: *mut c_void, s: *const u8) -> c_float = 0.0
        => stroke_font("glutStrokeLength", font).map_or(0.0, |f| f.length(&cptr::bytes(s)));
    fn glutStrokeLength(font: *mut c_void, s: *const u8) -> c_int = 0
        => stroke_font("glutStrokeLength", font).map_or(0, |f| (f.length(&cptr::bytes(s)) + 0.5) as c_int);
    fn glutStrokeHeight(font: *mut c_void) -> c_float = 0.0 => stroke_font("glutStrokeHeight", font).map_or(0.0, |f| f.height);
}

// ---- shapes ------------------------------------------------------------------

use shapes::polyhedra::Solid;
use shapes::teapot::Set;

fn shape(function: &str, draw: impl FnOnce()) {
    api::require_init(function);
    draw();
}

export! {
    fn glutSolidSphere(r: c_double, slices: c_int, stacks: c_int) => shape("glutSolidSphere", || shapes::round::sphere(r as f32, slices, stacks, false));
    fn glutWireSphere(r: c_double, slices: c_int, stacks: c_int) => shape("glutWireSphere", || shapes::round::sphere(r as f32, slices, stacks, true));
    fn glutSolidCone(b: c_double, h: c_double, slices: c_int, stacks: c_int) => shape("glutSolidCone", || shapes::round::cone(b as f32, h as f32, slices, stacks, false));
    fn glutWireCone(b: c_double, h: c_double, slices: c_int, stacks: c_int) => shape("glutWireCone", || shapes::round::cone(b as f32, h as f32, slices, stacks, true));
    fn glutSolidCylinder(r: c_double, h: c_double, slices: c_int, stacks: c_int) => shape("glutSolidCylinder", || shapes::round::cylinder(r as f32, h as f32, slices, stacks, false));
    fn glutWireCylinder(r: c_double, h: c_double, slices: c_int, stacks: c_int) => shape("glutWireCylinder", || shapes::round::cylinder(r as f32, h as f32, slices, stacks, true));
    fn glutSolidTorus(i: c_double, o: c_double, sides: c_int, rings: c_int) => shape("glutSolidTorus", || shapes::round::torus(i as f32, o as f32, sides, rings, false));
    fn glutWireTorus(i: c_double, o: c_double, sides: c_int, rings: c_int) => shape("glutWireTorus", || shapes::round::torus(i as f32, o as f32, sides, rings, true));
    fn glutSolidCube(size: c_double) => shape("glutSolidCube", || shapes::polyhedra::draw(Solid::Cube, size as f32, false));
    fn glutWireCube(size: c_double) => shape("glutWireCube", || shapes::polyhedra::draw(Solid::Cube, size as f32, true));
    fn glutSolidDodecahedron() => shape("glutSolidDodecahedron", || shapes::polyhedra::draw(Solid::Dodecahedron, 1.0, false));
    fn glutWireDodecahedron() => shape("glutWireDodecahedron", || shapes::polyhedra::draw(Solid::Dodecahedron, 1.0, true));
    fn glutSolidIcosahedron() => shape("glutSolidIcosahedron", || shapes::polyhedra::draw(Solid::Icosahedron, 1.0, false));
    fn glutWireIcosahedron() => shape("glutWireIcosahedron", || shapes::polyhedra::draw(Solid::Icosahedron, 1.0, true));
    fn glutSolidOctahedron() => shape("glutSolidOctahedron", || shapes::polyhedra::draw(Solid::Octahedron, 1.0, false));
    fn glutWireOctahedron() => shape("glutWireOctahedron", || shapes::polyhedra::draw(Solid::Octahedron, 1.0, true));
    fn glutSolidTetrahedron() => shape("glutSolidTetrahedron", || shapes::polyhedra::draw(Solid::Tetrahedron, 1.0, false));
    fn glutWireTetrahedron() => shape("glutWireTetrahedron", || shapes::polyhedra::draw(Solid::Tetrahedron, 1.0, true));
    fn glutSolidRhombicDodecahedron() => shape("glutSolidRhombicDodecahedron", || shapes::polyhedra::draw(Solid::RhombicDodecahedron, 1.0, false));
    fn glutWireRhombicDodecahedron() => shape("glutWireRhombicDodecahedron", || shapes::polyhedra::draw(Solid::RhombicDodecahedron, 1.0, true));
    fn glutSolidSierpinskiSponge(levels: c_int, offset: *const c_double, scale: c_double)
        => shape("glutSolidSierpinskiSponge", || shapes::polyhedra::sponge(levels, cptr::doubles3(offset), scale as f32, false));
    fn glutWireSierpinskiSponge(levels: c_int, offset: *const c_double, scale: c_double)
        => shape("glutWireSierpinskiSponge", || shapes::polyhedra::sponge(levels, cptr::doubles3(offset), scale as f32, true));
    fn glutSolidTeapot(size: c_double) => shape("glutSolidTeapot", || shapes::teapot::draw(Set::Teapot, size as f32, false));
    fn glutWireTeapot(size: c_double) => shape("glutWireTeapot", || shapes::teapot::draw(Set::Teapot, size as f32, true));
    fn glutSolidTeacup(size: c_double) => shape("glutSolidTeacup", || shapes::teapot::draw(Set::Teacup, size as f32, false));
    fn glutWireTeacup(size: c_double) => shape("glutWireTeacup", || shapes::teapot::draw(Set::Teacup, size as f32, true));
    fn glutSolidTeaspoon(size: c_double) => shape("glutSolidTeaspoon", || shapes::teapot::draw(Set::Teaspoon, size as f32, false));
    fn glutWireTeaspoon(size: c_double) => shape("glutWireTeaspoon", || shapes::teapot::draw(Set::Teaspoon, size as f32, true));
}
