//! glPushAttrib/glPopAttrib (compiled into display lists) and
//! glPushClientAttrib/glPopClientAttrib (client state: executed at once).

use super::{immediate, state_command};

type GLbitfield = u32;

#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    state_command(move |c| c.push_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopAttrib() {
    state_command(|c| c.pop_attrib())
}

#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    immediate(|c| c.push_client_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    immediate(|c| c.pop_client_attrib())
}
