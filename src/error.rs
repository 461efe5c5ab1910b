//! GL errors as the core reports them.
//!
//! Every fallible operation of the core returns [`GlResult`]; the C-ABI layer
//! records the error in the context, keeping the first one until `glGetError`
//! reads it (the spec's sticky-error rule).

/// The error codes of GL 1.x (values are the spec's).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum GlError {
    InvalidEnum = 0x0500,
    InvalidValue = 0x0501,
    InvalidOperation = 0x0502,
    StackOverflow = 0x0503,
    StackUnderflow = 0x0504,
    OutOfMemory = 0x0505,
}

impl GlError {
    /// The GLenum value `glGetError` returns for this error.
    pub const fn code(self) -> u32 {
        self as u32
    }
}

/// Result of a GL command in the core.
pub type GlResult<T = ()> = Result<T, GlError>;

/// `Err(InvalidValue)` unless `ok`.
pub fn check_value(ok: bool) -> GlResult {
    if ok {
        Ok(())
    } else {
        Err(GlError::InvalidValue)
    }
}
