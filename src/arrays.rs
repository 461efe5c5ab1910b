//! Vertex arrays: the client's array pointers and the draws that read them.
//!
//! In: glVertexPointer and friends (size, type, stride and an opaque
//! [`ClientPointer`]), glEnableClientState, and the array draws
//! (glArrayElement, glDrawArrays, glDrawElements ...). Out: [`ArrayBatch`]es of
//! [`SubmittedVertex`], drawn through [`Context::draw`] exactly like the
//! vertices of a glBegin/glEnd, so an array draw and the same data given in
//! immediate mode make the same picture.
//!
//! The application's memory is reached only through the [`ClientMemory`]
//! trait, which `src/ffi/arrays.rs` implements: the core hands it a pointer, a
//! byte offset and a length computed from the index range a draw references
//! (never more), and gets a byte slice back. No pointer is dereferenced or
//! offset here. Everything a draw needs is decoded at the call into owned
//! vertices, so a draw compiled into a display list keeps the values the
//! arrays had at compile time, as the spec says; attributes whose array is
//! disabled take the current value when the draw *executes*.
//!
//! Decoding goes array by array (one `match` on the type per array and draw,
//! then a monomorphised loop over the vertices). Attributes without an array
//! start as the current values, so a draw executed at once is drawn from the
//! vertices as read, moved, not copied; only a display list's copy is patched
//! with the current values when it runs. Measured (release, 256×256, a
//! 128×128 grid, 32 258 triangles, colour + normal arrays, glDrawElements of
//! GL_UNSIGNED_INT, per frame): fixedgl 55 ms with arrays vs 60 ms for the same
//! vertices in immediate mode; Mesa llvmpipe 53 ms vs 32 ms. An earlier
//! version that copied the batch and patched it in six passes took 2.1× the
//! immediate-mode time (at opt-level 1).
//!
//! Differences from Mesa, by choice: a draw reading an enabled array whose
//! pointer is null draws nothing and raises GL_INVALID_OPERATION (the spec
//! leaves it undefined; Mesa reads address 0); signed integer colours and
//! normals map to [−1, 1] by (2c + 1)/(2^b − 1) as GL 1.x says, where
//! llvmpipe's vertex fetch uses c/(2^(b−1) − 1); glInterleavedArrays also
//! disables the secondary-colour and fog-coordinate arrays (GL 2.1 §2.8),
//! which Mesa leaves alone.

use glam::Vec4;

use crate::consts::*;
use crate::context::Context;
use crate::enums::{Capability, PrimitiveMode};
use crate::error::{GlError, GlResult};
use crate::vertex::{CurrentAttribs, SubmittedVertex};

/// An address in the application's memory, as a pointer command received it.
/// The core stores and compares it but never dereferences or offsets it.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct ClientPointer(usize);

impl ClientPointer {
    pub const NULL: ClientPointer = ClientPointer(0);

    /// Wraps an address (only `src/ffi` makes these from real pointers).
    pub const fn from_addr(addr: usize) -> Self {
        Self(addr)
    }

    pub const fn addr(self) -> usize {
        self.0
    }

    pub const fn is_null(self) -> bool {
        self.0 == 0
    }
}

/// The application's address space, as the C layer exposes it.
pub trait ClientMemory {
    /// The `len` bytes that start `offset` bytes past `pointer`; `None` for a
    /// null pointer or a range that does not fit the address space.
    fn bytes(&self, pointer: ClientPointer, offset: usize, len: usize) -> Option<&[u8]>;
    /// `pointer` moved on by `offset` bytes (glInterleavedArrays).
    fn offset(&self, pointer: ClientPointer, offset: usize) -> ClientPointer;
}

/// Component types of the array commands.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ScalarType {
    Byte,
    UnsignedByte,
    Short,
    UnsignedShort,
    Int,
    UnsignedInt,
    Float,
    Double,
}

impl ScalarType {
    pub fn from_gl(raw: u32) -> GlResult<Self> {
        Ok(match raw {
            GL_BYTE => Self::Byte,
            GL_UNSIGNED_BYTE => Self::UnsignedByte,
            GL_SHORT => Self::Short,
            GL_UNSIGNED_SHORT => Self::UnsignedShort,
            GL_INT => Self::Int,
            GL_UNSIGNED_INT => Self::UnsignedInt,
            GL_FLOAT => Self::Float,
            GL_DOUBLE => Self::Double,
            _ => return Err(GlError::InvalidEnum),
        })
    }

    pub const fn to_gl(self) -> u32 {
        match self {
            Self::Byte => GL_BYTE,
            Self::UnsignedByte => GL_UNSIGNED_BYTE,
            Self::Short => GL_SHORT,
            Self::UnsignedShort => GL_UNSIGNED_SHORT,
            Self::Int => GL_INT,
            Self::UnsignedInt => GL_UNSIGNED_INT,
            Self::Float => GL_FLOAT,
            Self::Double => GL_DOUBLE,
        }
    }

    pub const fn bytes(self) -> usize {
        match self {
            Self::Byte | Self::UnsignedByte => 1,
            Self::Short | Self::UnsignedShort => 2,
            Self::Int | Self::UnsignedInt | Self::Float => 4,
            Self::Double => 8,
        }
    }
}

/// The eight client arrays of GL 1.4. `TexCoord` is the texture-coordinate
/// array of the client active texture unit (glClientActiveTexture);
/// `TexCoordUnit(u)` names a unit's array directly.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ClientArray {
    Vertex,
    Normal,
    Color,
    SecondaryColor,
    TexCoord,
    FogCoord,
    Index,
    EdgeFlag,
    TexCoordUnit(u8),
}

use ScalarType as T;

/// Storage slots: the eight arrays, then the texture-coordinate arrays of
/// units 1.. (unit 0's is the `TexCoord` slot).
const ARRAY_SLOTS: usize = 8 + crate::state::texture::MAX_TEXTURE_UNITS - 1;

impl ClientArray {
    pub const ALL: [ClientArray; 8] = [
        Self::Vertex,
        Self::Normal,
        Self::Color,
        Self::SecondaryColor,
        Self::TexCoord,
        Self::FogCoord,
        Self::Index,
        Self::EdgeFlag,
    ];

    /// The capability glEnableClientState names it by.
    pub fn from_gl(raw: u32) -> GlResult<Self> {
        Self::from_capability(Capability::try_from(raw)?).ok_or(GlError::InvalidEnum)
    }

    /// The array a glEnable capability stands for (Mesa accepts the arrays in glEnable).
    pub fn from_capability(cap: Capability) -> Option<Self> {
        Some(match cap {
            Capability::VertexArray => Self::Vertex,
            Capability::NormalArray => Self::Normal,
            Capability::ColorArray => Self::Color,
            Capability::SecondaryColorArray => Self::SecondaryColor,
            Capability::TextureCoordArray => Self::TexCoord,
            Capability::FogCoordArray => Self::FogCoord,
            Capability::IndexArray => Self::Index,
            Capability::EdgeFlagArray => Self::EdgeFlag,
            _ => return None,
        })
    }

    /// The storage slot; `TexCoord` must have been resolved to a unit first.
    fn index(self) -> usize {
        match self {
            Self::Vertex => 0,
            Self::Normal => 1,
            Self::Color => 2,
            Self::SecondaryColor => 3,
            Self::TexCoord | Self::TexCoordUnit(0) => 4,
            Self::FogCoord => 5,
            Self::Index => 6,
            Self::EdgeFlag => 7,
            Self::TexCoordUnit(u) => (7 + u as usize).min(ARRAY_SLOTS - 1),
        }
    }

    /// Sizes the pointer command accepts (GL 1.4 table 2.4).
    fn sizes(self) -> &'static [i32] {
        match self {
            Self::Vertex => &[2, 3, 4],
            Self::Normal | Self::SecondaryColor => &[3],
            Self::Color => &[3, 4],
            Self::TexCoord | Self::TexCoordUnit(_) => &[1, 2, 3, 4],
            Self::FogCoord | Self::Index | Self::EdgeFlag => &[1],
        }
    }

    /// Types the pointer command accepts (GL 1.4 table 2.4).
    fn types(self) -> &'static [ScalarType] {
        match self {
            Self::Vertex | Self::TexCoord | Self::TexCoordUnit(_) => &[T::Short, T::Int, T::Float, T::Double],
            Self::Normal => &[T::Byte, T::Short, T::Int, T::Float, T::Double],
            Self::Color | Self::SecondaryColor => {
                &[T::Byte, T::UnsignedByte, T::Short, T::UnsignedShort, T::Int, T::UnsignedInt, T::Float, T::Double]
            }
            Self::FogCoord => &[T::Float, T::Double],
            Self::Index => &[T::UnsignedByte, T::Short, T::Int, T::Float, T::Double],
            Self::EdgeFlag => &[T::UnsignedByte],
        }
    }

    /// Whether integer components map to [0, 1] / [−1, 1] (colours, normals).
    fn normalized(self) -> bool {
        matches!(self, Self::Normal | Self::Color | Self::SecondaryColor)
    }
}

/// One array's pointer state.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    pub enabled: bool,
    pub size: i32,
    pub ty: ScalarType,
    /// The stride as given (0: tightly packed).
    pub stride: i32,
    pub pointer: ClientPointer,
}

impl ArrayPointer {
    const fn initial(size: i32, ty: ScalarType) -> Self {
        Self { enabled: false, size, ty, stride: 0, pointer: ClientPointer::NULL }
    }

    /// Bytes of one element.
    pub fn element_bytes(&self) -> usize {
        self.size as usize * self.ty.bytes()
    }

    /// Bytes from one element to the next.
    pub fn effective_stride(&self) -> usize {
        if self.stride == 0 {
            self.element_bytes()
        } else {
            self.stride as usize
        }
    }
}

/// The vertex-array state of a context (GL_CLIENT_VERTEX_ARRAY_BIT).
///
/// This is the one place the arrays' enables live: glEnable(GL_VERTEX_ARRAY)
/// and glIsEnabled(GL_VERTEX_ARRAY) are redirected here, so the server
/// capability set never holds them.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct ClientArrays {
    arrays: [ArrayPointer; ARRAY_SLOTS],
    /// glClientActiveTexture: the unit `ClientArray::TexCoord` means.
    pub client_unit: u8,
}

impl Default for ClientArrays {
    fn default() -> Self {
        let mut arrays = [ArrayPointer::initial(4, T::Float); ARRAY_SLOTS];
        arrays[ClientArray::Normal.index()].size = 3;
        arrays[ClientArray::SecondaryColor.index()].size = 3;
        arrays[ClientArray::FogCoord.index()].size = 1;
        arrays[ClientArray::Index.index()].size = 1;
        arrays[ClientArray::EdgeFlag.index()] = ArrayPointer::initial(1, T::UnsignedByte);
        Self { arrays, client_unit: 0 }
    }
}

impl ClientArrays {
    /// `TexCoord` as the client active unit's array.
    fn resolve(&self, array: ClientArray) -> ClientArray {
        match array {
            ClientArray::TexCoord => ClientArray::TexCoordUnit(self.client_unit),
            a => a,
        }
    }

    pub fn get(&self, array: ClientArray) -> &ArrayPointer {
        &self.arrays[self.resolve(array).index()]
    }

    fn get_mut(&mut self, array: ClientArray) -> &mut ArrayPointer {
        let slot = self.resolve(array).index();
        &mut self.arrays[slot]
    }

    pub fn is_enabled(&self, array: ClientArray) -> bool {
        self.get(array).enabled
    }
}

/// Which attributes of an [`ArrayBatch`] came from arrays (the others take the
/// current values when the batch is drawn).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct AttribMask {
    pub position: bool,
    pub color: bool,
    pub secondary_color: bool,
    pub normal: bool,
    /// Per texture unit.
    pub tex_coord: [bool; crate::state::texture::MAX_TEXTURE_UNITS],
    pub fog_coord: bool,
    pub edge_flag: bool,
}

/// The vertices one array draw read, decoded and owned.
#[derive(Clone, Debug)]
pub struct ArrayBatch {
    pub mode: PrimitiveMode,
    pub vertices: Vec<SubmittedVertex>,
    pub from_arrays: AttribMask,
    /// Read through indices (glDrawElements and its kin): Mesa splits such
    /// quads on v1–v3 (`primitive::QuadDiagonal`).
    pub indexed: bool,
}

/// The index type of glDrawElements.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum IndexType {
    UnsignedByte,
    UnsignedShort,
    UnsignedInt,
}

impl IndexType {
    pub fn from_gl(raw: u32) -> GlResult<Self> {
        Ok(match raw {
            GL_UNSIGNED_BYTE => Self::UnsignedByte,
            GL_UNSIGNED_SHORT => Self::UnsignedShort,
            GL_UNSIGNED_INT => Self::UnsignedInt,
            _ => return Err(GlError::InvalidEnum),
        })
    }

    fn bytes(self) -> usize {
        match self {
            Self::UnsignedByte => 1,
            Self::UnsignedShort => 2,
            Self::UnsignedInt => 4,
        }
    }
}

/// The layout of one glInterleavedArrays format (GL 1.4 table 2.5).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct InterleavedLayout {
    /// Texture coordinate size (0: no texture coordinates).
    pub tex_size: i32,
    /// Colour size and type (0: no colour).
    pub color_size: i32,
    pub color_type: ScalarType,
    pub normal: bool,
    pub vertex_size: i32,
    /// Byte offsets of colour, normal and vertex in an element.
    pub color_offset: usize,
    pub normal_offset: usize,
    pub vertex_offset: usize,
    /// The stride used when the caller gives 0.
    pub stride: usize,
}

impl InterleavedLayout {
    pub fn from_gl(format: u32) -> GlResult<Self> {
        const F: usize = 4; // sizeof(GLfloat)
        const C: usize = 4; // 4 · sizeof(GLubyte), rounded up to a float
        // (tex, colour size, colour type, normal, vertex size, pc, pn, pv, s)
        let l = |t, cs, ct, n, v, pc, pn, pv, s| InterleavedLayout {
            tex_size: t,
            color_size: cs,
            color_type: ct,
            normal: n,
            vertex_size: v,
            color_offset: pc,
            normal_offset: pn,
            vertex_offset: pv,
            stride: s,
        };
        let (ub, fl) = (T::UnsignedByte, T::Float);
        Ok(match format {
            GL_V2F => l(0, 0, fl, false, 2, 0, 0, 0, 2 * F),
            GL_V3F => l(0, 0, fl, false, 3, 0, 0, 0, 3 * F),
            GL_C4UB_V2F => l(0, 4, ub, false, 2, 0, 0, C, C + 2 * F),
            GL_C4UB_V3F => l(0, 4, ub, false, 3, 0, 0, C, C + 3 * F),
            GL_C3F_V3F => l(0, 3, fl, false, 3, 0, 0, 3 * F, 6 * F),
            GL_N3F_V3F => l(0, 0, fl, true, 3, 0, 0, 3 * F, 6 * F),
            GL_C4F_N3F_V3F => l(0, 4, fl, true, 3, 0, 4 * F, 7 * F, 10 * F),
            GL_T2F_V3F => l(2, 0, fl, false, 3, 0, 0, 2 * F, 5 * F),
            GL_T4F_V4F => l(4, 0, fl, false, 4, 0, 0, 4 * F, 8 * F),
            GL_T2F_C4UB_V3F => l(2, 4, ub, false, 3, 2 * F, 0, C + 2 * F, C + 5 * F),
            GL_T2F_C3F_V3F => l(2, 3, fl, false, 3, 2 * F, 0, 5 * F, 8 * F),
            GL_T2F_N3F_V3F => l(2, 0, fl, true, 3, 0, 2 * F, 5 * F, 8 * F),
            GL_T2F_C4F_N3F_V3F => l(2, 4, fl, true, 3, 2 * F, 6 * F, 9 * F, 12 * F),
            GL_T4F_C4F_N3F_V4F => l(4, 4, fl, true, 4, 4 * F, 8 * F, 11 * F, 15 * F),
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

/// A component type as stored in client memory.
trait Scalar: Copy {
    const BYTES: usize;
    fn read(bytes: &[u8]) -> Self;
    /// As a coordinate: the plain value.
    fn value(self) -> f32;
    /// As a colour or normal component (GL 2.1 table 2.9).
    fn normalized(self) -> f32;
}

macro_rules! scalar {
    ($t:ty, $bytes:expr, $norm:expr) => {
        impl Scalar for $t {
            const BYTES: usize = $bytes;
            #[inline(always)]
            fn read(bytes: &[u8]) -> Self {
                let mut raw = [0u8; $bytes];
                raw.copy_from_slice(&bytes[..$bytes]);
                <$t>::from_ne_bytes(raw)
            }
            #[inline(always)]
            fn value(self) -> f32 {
                self as f32
            }
            #[inline(always)]
            fn normalized(self) -> f32 {
                let f: fn($t) -> f32 = $norm;
                f(self)
            }
        }
    };
}
scalar!(i8, 1, |c| ((2.0 * c as f64 + 1.0) / 255.0) as f32);
scalar!(u8, 1, |c| (c as f64 / 255.0) as f32);
scalar!(i16, 2, |c| ((2.0 * c as f64 + 1.0) / 65535.0) as f32);
scalar!(u16, 2, |c| (c as f64 / 65535.0) as f32);
scalar!(i32, 4, |c| ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32);
scalar!(u32, 4, |c| (c as f64 / 4294967295.0) as f32);
scalar!(f32, 4, |c| c);
scalar!(f64, 8, |c| c as f32);

/// One array's bytes for a draw: the slice covers elements `base..=max`.
struct Column<'a> {
    bytes: &'a [u8],
    base: usize,
    stride: usize,
    size: usize,
    ty: ScalarType,
    normalized: bool,
}

impl Column<'_> {
    /// Calls `put(k, value)` for the k-th index, components past `size` from `default`.
    fn decode(&self, indices: &[u32], default: Vec4, put: impl FnMut(usize, Vec4)) {
        match self.ty {
            T::Byte => self.decode_as::<i8>(indices, default, put),
            T::UnsignedByte => self.decode_as::<u8>(indices, default, put),
            T::Short => self.decode_as::<i16>(indices, default, put),
            T::UnsignedShort => self.decode_as::<u16>(indices, default, put),
            T::Int => self.decode_as::<i32>(indices, default, put),
            T::UnsignedInt => self.decode_as::<u32>(indices, default, put),
            T::Float => self.decode_as::<f32>(indices, default, put),
            T::Double => self.decode_as::<f64>(indices, default, put),
        }
    }

    fn decode_as<S: Scalar>(&self, indices: &[u32], default: Vec4, mut put: impl FnMut(usize, Vec4)) {
        let convert: fn(S) -> f32 = if self.normalized { S::normalized } else { S::value };
        let size = self.size.min(4);
        for (k, &i) in indices.iter().enumerate() {
            let at = (i as usize - self.base) * self.stride;
            let mut v = default.to_array();
            if let Some(element) = self.bytes.get(at..at + size * S::BYTES) {
                for (c, out) in v.iter_mut().take(size).enumerate() {
                    *out = convert(S::read(&element[c * S::BYTES..]));
                }
            }
            put(k, Vec4::from_array(v));
        }
    }
}

/// What a draw reads: the indices it references, in order.
pub enum Indices {
    /// glDrawArrays: `first, first + 1, ...`, `count` of them.
    Range { first: u32, count: u32 },
    /// glDrawElements: explicit indices.
    List(Vec<u32>),
}

impl Indices {
    fn into_vec(self) -> GlResult<Vec<u32>> {
        match self {
            Indices::Range { first, count } => {
                let mut v = Vec::new();
                v.try_reserve_exact(count as usize).map_err(|_| GlError::OutOfMemory)?;
                v.extend(first..first.saturating_add(count));
                Ok(v)
            }
            Indices::List(v) => Ok(v),
        }
    }
}

impl Context {
    /// gl*Pointer: `size`, the raw `ty` and `stride` are checked as the spec says.
    pub fn array_pointer(&mut self, array: ClientArray, size: i32, ty: u32, stride: i32, pointer: ClientPointer) -> GlResult {
        self.require_outside_begin_end()?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let ty = if array == ClientArray::EdgeFlag { T::UnsignedByte } else { ScalarType::from_gl(ty)? };
        if !array.types().contains(&ty) {
            return Err(GlError::InvalidEnum);
        }
        if !array.sizes().contains(&size) {
            return Err(GlError::InvalidValue);
        }
        let a = self.arrays.get_mut(array);
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.pointer = pointer;
        Ok(())
    }

    /// glEnableClientState / glDisableClientState.
    pub fn client_state(&mut self, array: ClientArray, on: bool) -> GlResult {
        self.require_outside_begin_end()?;
        self.arrays.get_mut(array).enabled = on;
        Ok(())
    }

    /// glInterleavedArrays.
    pub fn interleaved_arrays(&mut self, format: u32, stride: i32, pointer: ClientPointer, memory: &dyn ClientMemory) -> GlResult {
        self.require_outside_begin_end()?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let layout = InterleavedLayout::from_gl(format)?;
        let stride = if stride == 0 { layout.stride } else { stride as usize };
        let stride = i32::try_from(stride).map_err(|_| GlError::InvalidValue)?;
        for off in [ClientArray::EdgeFlag, ClientArray::Index, ClientArray::SecondaryColor, ClientArray::FogCoord] {
            self.arrays.get_mut(off).enabled = false;
        }
        let mut set = |array: ClientArray, size: i32, ty: ScalarType, offset: usize| {
            let a = self.arrays.get_mut(array);
            a.enabled = size > 0;
            if size > 0 {
                *a = ArrayPointer { enabled: true, size, ty, stride, pointer: memory.offset(pointer, offset) };
            }
        };
        set(ClientArray::TexCoord, layout.tex_size, T::Float, 0);
        set(ClientArray::Color, layout.color_size, layout.color_type, layout.color_offset);
        set(ClientArray::Normal, if layout.normal { 3 } else { 0 }, T::Float, layout.normal_offset);
        set(ClientArray::Vertex, layout.vertex_size, T::Float, layout.vertex_offset);
        Ok(())
    }

    /// glGetPointerv for the array pointers.
    pub fn array_pointer_value(&self, pname: u32) -> GlResult<ClientPointer> {
        let array = match pname {
            GL_VERTEX_ARRAY_POINTER => ClientArray::Vertex,
            GL_NORMAL_ARRAY_POINTER => ClientArray::Normal,
            GL_COLOR_ARRAY_POINTER => ClientArray::Color,
            GL_SECONDARY_COLOR_ARRAY_POINTER => ClientArray::SecondaryColor,
            GL_TEXTURE_COORD_ARRAY_POINTER => ClientArray::TexCoord,
            GL_FOG_COORD_ARRAY_POINTER => ClientArray::FogCoord,
            GL_INDEX_ARRAY_POINTER => ClientArray::Index,
            GL_EDGE_FLAG_ARRAY_POINTER => ClientArray::EdgeFlag,
            // Feedback and selection do not exist yet: their buffers are unset.
            GL_FEEDBACK_BUFFER_POINTER | GL_SELECTION_BUFFER_POINTER => return Ok(ClientPointer::NULL),
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(self.arrays.get(array).pointer)
    }

    /// The vertex-array pnames of glGet.
    pub fn query_arrays(&self, pname: u32) -> Option<crate::query::Value> {
        use crate::query::Value;
        let a = |array| self.arrays.get(array);
        let int = |v: i64| Some(Value::Ints(vec![v]));
        let (array, what) = match pname {
            GL_VERTEX_ARRAY_SIZE => (ClientArray::Vertex, 0),
            GL_VERTEX_ARRAY_TYPE => (ClientArray::Vertex, 1),
            GL_VERTEX_ARRAY_STRIDE => (ClientArray::Vertex, 2),
            GL_NORMAL_ARRAY_TYPE => (ClientArray::Normal, 1),
            GL_NORMAL_ARRAY_STRIDE => (ClientArray::Normal, 2),
            GL_COLOR_ARRAY_SIZE => (ClientArray::Color, 0),
            GL_COLOR_ARRAY_TYPE => (ClientArray::Color, 1),
            GL_COLOR_ARRAY_STRIDE => (ClientArray::Color, 2),
            GL_SECONDARY_COLOR_ARRAY_SIZE => (ClientArray::SecondaryColor, 0),
            GL_SECONDARY_COLOR_ARRAY_TYPE => (ClientArray::SecondaryColor, 1),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => (ClientArray::SecondaryColor, 2),
            GL_TEXTURE_COORD_ARRAY_SIZE => (ClientArray::TexCoord, 0),
            GL_TEXTURE_COORD_ARRAY_TYPE => (ClientArray::TexCoord, 1),
            GL_TEXTURE_COORD_ARRAY_STRIDE => (ClientArray::TexCoord, 2),
            GL_FOG_COORD_ARRAY_TYPE => (ClientArray::FogCoord, 1),
            GL_FOG_COORD_ARRAY_STRIDE => (ClientArray::FogCoord, 2),
            GL_INDEX_ARRAY_TYPE => (ClientArray::Index, 1),
            GL_INDEX_ARRAY_STRIDE => (ClientArray::Index, 2),
            GL_EDGE_FLAG_ARRAY_STRIDE => (ClientArray::EdgeFlag, 2),
            _ => return None,
        };
        match what {
            0 => int(a(array).size as i64),
            1 => int(a(array).ty.to_gl() as i64),
            _ => int(a(array).stride as i64),
        }
    }

    /// Reads the vertices `indices` references from the enabled arrays.
    /// `Ok(None)`: the vertex array is disabled (nothing is drawn, GL 1.4 §2.8).
    fn fetch(&self, indices: &[u32], memory: &dyn ClientMemory, need_vertex: bool) -> GlResult<Option<(Vec<SubmittedVertex>, AttribMask)>> {
        if need_vertex && !self.arrays.is_enabled(ClientArray::Vertex) {
            return Ok(None);
        }
        let (Some(&min), Some(&max)) = (indices.iter().min(), indices.iter().max()) else {
            return Ok(Some((Vec::new(), AttribMask::default())));
        };
        let column = |array: ClientArray| -> GlResult<Option<Column<'_>>> {
            let a = self.arrays.get(array);
            if !a.enabled {
                return Ok(None);
            }
            let stride = a.effective_stride();
            let offset = (min as usize).checked_mul(stride).ok_or(GlError::InvalidValue)?;
            let len = ((max - min) as usize)
                .checked_mul(stride)
                .and_then(|l| l.checked_add(a.element_bytes()))
                .ok_or(GlError::InvalidValue)?;
            // A null pointer with the array enabled: undefined in the spec; refused here.
            let bytes = memory.bytes(a.pointer, offset, len).ok_or(GlError::InvalidOperation)?;
            Ok(Some(Column { bytes, base: min as usize, stride, size: a.size as usize, ty: a.ty, normalized: array.normalized() }))
        };
        // Attributes without an array start as the current values, so a draw
        // executed at once needs no second pass (a display list patches them).
        let blank = SubmittedVertex { position: Vec4::new(0.0, 0.0, 0.0, 1.0), attribs: self.current };
        let mut out = Vec::new();
        out.try_reserve_exact(indices.len()).map_err(|_| GlError::OutOfMemory)?;
        out.resize(indices.len(), blank);
        let mut mask = AttribMask::default();
        let w = Vec4::new(0.0, 0.0, 0.0, 1.0);
        if let Some(c) = column(ClientArray::Vertex)? {
            mask.position = true;
            c.decode(indices, w, |k, v| out[k].position = v);
        }
        if let Some(c) = column(ClientArray::Normal)? {
            mask.normal = true;
            c.decode(indices, Vec4::ZERO, |k, v| out[k].attribs.normal = v.truncate().into());
        }
        if let Some(c) = column(ClientArray::Color)? {
            mask.color = true;
            c.decode(indices, Vec4::ONE, |k, v| out[k].attribs.color = v);
        }
        if let Some(c) = column(ClientArray::SecondaryColor)? {
            mask.secondary_color = true;
            c.decode(indices, Vec4::ONE, |k, v| out[k].attribs.secondary_color = v.truncate().extend(1.0));
        }
        for u in 0..crate::state::texture::MAX_TEXTURE_UNITS {
            if let Some(c) = column(ClientArray::TexCoordUnit(u as u8))? {
                mask.tex_coord[u] = true;
                c.decode(indices, w, |k, v| out[k].attribs.tex_coords[u] = v);
            }
        }
        if let Some(c) = column(ClientArray::FogCoord)? {
            mask.fog_coord = true;
            c.decode(indices, Vec4::ZERO, |k, v| out[k].attribs.fog_coord = v.x);
        }
        if let Some(c) = column(ClientArray::EdgeFlag)? {
            mask.edge_flag = true;
            c.decode(indices, Vec4::ZERO, |k, v| out[k].attribs.edge_flag = v.x != 0.0);
        }
        // The index array only matters in colour-index mode, which fixedgl does not have.
        Ok(Some((out, mask)))
    }

    /// glArrayElement: element `i` of the enabled arrays, read now.
    pub fn fetch_element(&self, i: i32, memory: &dyn ClientMemory) -> GlResult<(SubmittedVertex, AttribMask)> {
        let i = u32::try_from(i).map_err(|_| GlError::InvalidValue)?;
        let (vertices, mask) = self.fetch(&[i], memory, false)?.unwrap_or_default();
        let v = vertices.first().copied().unwrap_or(SubmittedVertex { position: Vec4::W, attribs: self.current });
        Ok((v, mask))
    }

    /// Executes an element glArrayElement read: sets the current attributes
    /// its arrays give, then issues the vertex (if the vertex array is on).
    pub fn array_element(&mut self, v: &SubmittedVertex, mask: AttribMask) -> GlResult {
        let c = &mut self.current;
        if mask.normal {
            c.normal = v.attribs.normal;
        }
        if mask.color {
            c.color = v.attribs.color;
        }
        if mask.secondary_color {
            c.secondary_color = v.attribs.secondary_color;
        }
        for (u, &from_array) in mask.tex_coord.iter().enumerate() {
            if from_array {
                c.tex_coords[u] = v.attribs.tex_coords[u];
            }
        }
        if mask.fog_coord {
            c.fog_coord = v.attribs.fog_coord;
        }
        if mask.edge_flag {
            c.edge_flag = v.attribs.edge_flag;
        }
        if mask.position {
            self.vertex(v.position)?;
        }
        Ok(())
    }

    /// Reads what a draw references, now. `Ok(None)`: nothing to draw (the
    /// vertex array is disabled).
    fn fetch_draw(&self, mode: PrimitiveMode, indices: Indices, memory: &dyn ClientMemory) -> GlResult<Option<ArrayBatch>> {
        let indexed = matches!(indices, Indices::List(_));
        let indices = indices.into_vec()?;
        Ok(self.fetch(&indices, memory, true)?.map(|(vertices, from_arrays)| ArrayBatch { mode, vertices, from_arrays, indexed }))
    }

    /// glDrawArrays: checks its arguments and reads the vertices.
    pub fn fetch_draw_arrays(&self, mode: u32, first: i32, count: i32, memory: &dyn ClientMemory) -> GlResult<Option<ArrayBatch>> {
        let mode = PrimitiveMode::try_from(mode)?;
        if first < 0 || count < 0 {
            return Err(GlError::InvalidValue);
        }
        self.require_outside_begin_end()?;
        self.fetch_draw(mode, Indices::Range { first: first as u32, count: count as u32 }, memory)
    }

    /// glDrawElements / glDrawRangeElements: checks, reads the indices, then the vertices.
    pub fn fetch_draw_elements(&self, mode: u32, count: i32, ty: u32, indices: ClientPointer, memory: &dyn ClientMemory) -> GlResult<Option<ArrayBatch>> {
        let mode = PrimitiveMode::try_from(mode)?;
        let indices = self.fetch_indices(count, ty, indices, memory)?;
        self.require_outside_begin_end()?;
        self.fetch_draw(mode, indices, memory)
    }

    /// glMultiDrawArrays: every count is checked before anything is read.
    pub fn fetch_multi_draw_arrays(&self, mode: u32, firsts: &[i32], counts: &[i32], memory: &dyn ClientMemory) -> GlResult<Vec<ArrayBatch>> {
        PrimitiveMode::try_from(mode)?;
        if firsts.iter().chain(counts).any(|&v| v < 0) {
            return Err(GlError::InvalidValue);
        }
        let mut out = Vec::new();
        for (&first, &count) in firsts.iter().zip(counts) {
            out.extend(self.fetch_draw_arrays(mode, first, count, memory)?);
        }
        Ok(out)
    }

    /// glMultiDrawElements.
    pub fn fetch_multi_draw_elements(&self, mode: u32, counts: &[i32], ty: u32, pointers: &[ClientPointer], memory: &dyn ClientMemory) -> GlResult<Vec<ArrayBatch>> {
        PrimitiveMode::try_from(mode)?;
        IndexType::from_gl(ty)?;
        if counts.iter().any(|&v| v < 0) {
            return Err(GlError::InvalidValue);
        }
        let mut out = Vec::new();
        for (&count, &pointer) in counts.iter().zip(pointers) {
            out.extend(self.fetch_draw_elements(mode, count, ty, pointer, memory)?);
        }
        Ok(out)
    }

    /// The indices of glDrawElements, read from client memory.
    pub fn fetch_indices(&self, count: i32, ty: u32, pointer: ClientPointer, memory: &dyn ClientMemory) -> GlResult<Indices> {
        let ty = IndexType::from_gl(ty)?;
        if count < 0 {
            return Err(GlError::InvalidValue);
        }
        let count = count as usize;
        if count == 0 {
            return Ok(Indices::List(Vec::new()));
        }
        let len = count.checked_mul(ty.bytes()).ok_or(GlError::InvalidValue)?;
        let bytes = memory.bytes(pointer, 0, len).ok_or(GlError::InvalidOperation)?;
        let list = match ty {
            IndexType::UnsignedByte => bytes.iter().map(|&b| b as u32).collect(),
            IndexType::UnsignedShort => bytes.chunks_exact(2).map(|b| u16::read(b) as u32).collect(),
            IndexType::UnsignedInt => bytes.chunks_exact(4).map(u32::read).collect(),
        };
        Ok(Indices::List(list))
    }

    /// Draws a batch just read, not compiled: its attributes without an array
    /// already hold the current values, and its storage is reused.
    pub fn draw_array_batch_now(&mut self, batch: ArrayBatch) -> GlResult {
        self.state_change()?;
        let mut vertices = batch.vertices;
        if batch.mode == PrimitiveMode::Quads {
            vertices.truncate(vertices.len() / 4 * 4);
        }
        if batch.indexed {
            self.draw_quads_on_v1v3(batch.mode, &vertices);
        } else {
            self.draw(batch.mode, &vertices);
        }
        if vertices.capacity() > self.vertex_pool.capacity() {
            self.vertex_pool = vertices;
        }
        Ok(())
    }

    /// Draws a batch an array draw read, from a display list (or compiling
    /// with GL_COMPILE_AND_EXECUTE): attributes without an array take the
    /// current values now.
    pub fn draw_array_batch(&mut self, batch: &ArrayBatch) -> GlResult {
        self.state_change()?;
        let mut vertices = std::mem::take(&mut self.vertex_pool);
        vertices.clear();
        vertices.extend_from_slice(&batch.vertices);
        let cur = self.current;
        let m = batch.from_arrays;
        // One branch per attribute and draw, none per vertex.
        let fill = |vertices: &mut Vec<SubmittedVertex>, f: &dyn Fn(&mut CurrentAttribs)| vertices.iter_mut().for_each(|v| f(&mut v.attribs));
        if !m.color {
            fill(&mut vertices, &|a| a.color = cur.color);
        }
        if !m.secondary_color {
            fill(&mut vertices, &|a| a.secondary_color = cur.secondary_color);
        }
        if !m.normal {
            fill(&mut vertices, &|a| a.normal = cur.normal);
        }
        for (u, &from_array) in m.tex_coord.iter().enumerate() {
            if !from_array {
                fill(&mut vertices, &|a| a.tex_coords[u] = cur.tex_coords[u]);
            }
        }
        if !m.fog_coord {
            fill(&mut vertices, &|a| a.fog_coord = cur.fog_coord);
        }
        if !m.edge_flag {
            fill(&mut vertices, &|a| a.edge_flag = cur.edge_flag);
        }
        // glMaterial snapshot index: the one in effect now.
        fill(&mut vertices, &|a| a.material = cur.material);
        if batch.mode == PrimitiveMode::Quads {
            vertices.truncate(vertices.len() / 4 * 4);
        }
        // Run from a display list, quads split on v1–v3, indexed or not; the
        // execution of GL_COMPILE_AND_EXECUTE splits them on v0–v2, indexed
        // or not (both as Mesa: c-tests/arrays/quads_split.c).
        if self.lists.is_executing() {
            self.draw_quads_on_v1v3(batch.mode, &vertices);
        } else {
            self.draw(batch.mode, &vertices);
        }
        self.vertex_pool = vertices;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::Visual;
    use crate::framebuffer::ColorFormat;

    /// Test memory: one buffer at address `at`.
    struct Buffer(Vec<u8>, usize);

    impl ClientMemory for Buffer {
        fn bytes(&self, pointer: ClientPointer, offset: usize, len: usize) -> Option<&[u8]> {
            let start = (pointer.addr() + offset).checked_sub(self.1)?;
            self.0.get(start..start + len)
        }
        fn offset(&self, pointer: ClientPointer, offset: usize) -> ClientPointer {
            ClientPointer::from_addr(pointer.addr() + offset)
        }
    }

    /// `values` (as f64) encoded as `ty`, native byte order.
    fn encode(ty: ScalarType, values: &[f64]) -> Vec<u8> {
        values
            .iter()
            .flat_map(|&v| match ty {
                T::Byte => (v as i8).to_ne_bytes().to_vec(),
                T::UnsignedByte => (v as u8).to_ne_bytes().to_vec(),
                T::Short => (v as i16).to_ne_bytes().to_vec(),
                T::UnsignedShort => (v as u16).to_ne_bytes().to_vec(),
                T::Int => (v as i32).to_ne_bytes().to_vec(),
                T::UnsignedInt => (v as u32).to_ne_bytes().to_vec(),
                T::Float => (v as f32).to_ne_bytes().to_vec(),
                T::Double => v.to_ne_bytes().to_vec(),
            })
            .collect()
    }

    #[test]
    fn every_allowed_type_of_every_array_decodes() {
        let all = [T::Byte, T::UnsignedByte, T::Short, T::UnsignedShort, T::Int, T::UnsignedInt, T::Float, T::Double];
        for array in ClientArray::ALL {
            if array == ClientArray::EdgeFlag {
                continue;
            }
            for ty in all {
                let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 0, stencil_bits: 0, accum_bits: 0 });
                let size = *array.sizes().last().unwrap();
                let allowed = array.types().contains(&ty);
                let result = c.array_pointer(array, size, ty.to_gl(), 0, ClientPointer::from_addr(1));
                assert_eq!(result.is_ok(), allowed, "{array:?} {ty:?}");
                if !allowed {
                    assert_eq!(result, Err(GlError::InvalidEnum));
                    continue;
                }
                // Element 1 holds 1, 2, 3, 4 (or the type's maximum for normalised integers).
                let max = match ty {
                    T::Byte => 127.0,
                    T::UnsignedByte => 255.0,
                    T::Short => 32767.0,
                    T::UnsignedShort => 65535.0,
                    T::Int => i32::MAX as f64,
                    T::UnsignedInt => u32::MAX as f64,
                    _ => 1.0,
                };
                let norm = array.normalized();
                let element: Vec<f64> = (1..=size).map(|k| if norm { max } else { k as f64 }).collect();
                let mut values = vec![0.0; size as usize];
                values.extend(&element);
                let memory = Buffer(encode(ty, &values), 1);
                c.client_state(array, true).unwrap();
                let (v, mask) = c.fetch_element(1, &memory).unwrap();
                let a = &v.attribs;
                let got: Vec<f32> = match array {
                    ClientArray::Vertex => v.position.to_array()[..size as usize].to_vec(),
                    ClientArray::Normal => a.normal.to_array().to_vec(),
                    ClientArray::Color => a.color.to_array().to_vec(),
                    ClientArray::SecondaryColor => a.secondary_color.to_array()[..3].to_vec(),
                    ClientArray::TexCoord => a.tex_coords[0].to_array().to_vec(),
                    ClientArray::FogCoord => vec![a.fog_coord],
                    _ => continue, // the index array feeds nothing in RGBA mode
                };
                let want: Vec<f32> = element.iter().map(|&e| if norm { 1.0 } else { e as f32 }).collect();
                assert_eq!(got, want, "{array:?} {ty:?}");
                assert!(mask.color == (array == ClientArray::Color) && mask.position == (array == ClientArray::Vertex));
            }
        }
    }

    #[test]
    fn short_elements_get_the_default_components() {
        let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 0, stencil_bits: 0, accum_bits: 0 });
        let memory = Buffer(encode(T::Float, &[0.5, 0.25, 0.75, 3.0, 4.0]), 1);
        c.array_pointer(ClientArray::Color, 3, GL_FLOAT, 0, ClientPointer::from_addr(1)).unwrap();
        c.array_pointer(ClientArray::Vertex, 2, GL_FLOAT, 0, ClientPointer::from_addr(13)).unwrap();
        c.array_pointer(ClientArray::TexCoord, 1, GL_FLOAT, 0, ClientPointer::from_addr(1)).unwrap();
        for a in [ClientArray::Color, ClientArray::Vertex, ClientArray::TexCoord] {
            c.client_state(a, true).unwrap();
        }
        let (v, _) = c.fetch_element(0, &memory).unwrap();
        assert_eq!(v.attribs.color, Vec4::new(0.5, 0.25, 0.75, 1.0));
        assert_eq!(v.position, Vec4::new(3.0, 4.0, 0.0, 1.0));
        assert_eq!(v.attribs.tex_coords[0], Vec4::new(0.5, 0.0, 0.0, 1.0));
        // glArrayElement sets the current colour; the vertex is dropped outside glBegin.
        c.array_element(&v, AttribMask { color: true, ..AttribMask::default() }).unwrap();
        assert_eq!(c.current.color, Vec4::new(0.5, 0.25, 0.75, 1.0));
    }

    #[test]
    fn a_draw_reads_only_the_referenced_range() {
        let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 0, stencil_bits: 0, accum_bits: 0 });
        // Only elements 5 and 6 of the array exist in memory (8 bytes each).
        let memory = Buffer(encode(T::Float, &[5.0, 5.0, 6.0, 6.0]), 1 + 5 * 8);
        c.array_pointer(ClientArray::Vertex, 2, GL_FLOAT, 0, ClientPointer::from_addr(1)).unwrap();
        c.client_state(ClientArray::Vertex, true).unwrap();
        let b = c.fetch_draw_arrays(GL_LINES, 5, 2, &memory).unwrap().unwrap();
        assert_eq!(b.vertices[1].position, Vec4::new(6.0, 6.0, 0.0, 1.0));
        // Element 4 or 7 is outside the memory: the read fails, nothing is drawn.
        assert_eq!(c.fetch_draw_arrays(GL_LINES, 4, 2, &memory).err(), Some(GlError::InvalidOperation));
        assert_eq!(c.fetch_draw_arrays(GL_LINES, 6, 2, &memory).err(), Some(GlError::InvalidOperation));
    }

    #[test]
    fn normalisation_follows_table_2_9() {
        assert_eq!(255u8.normalized(), 1.0);
        assert_eq!(0u8.normalized(), 0.0);
        assert_eq!(127i8.normalized(), 1.0);
        assert_eq!((-128i8).normalized(), -1.0);
        assert_eq!(65535u16.normalized(), 1.0);
        assert_eq!(i32::MAX.normalized(), 1.0);
        assert_eq!(u32::MAX.normalized(), 1.0);
        assert_eq!(7i16.value(), 7.0);
    }

    #[test]
    fn interleaved_strides_match_table_2_5() {
        let s = |f| InterleavedLayout::from_gl(f).unwrap().stride;
        assert_eq!(s(GL_V2F), 8);
        assert_eq!(s(GL_V3F), 12);
        assert_eq!(s(GL_C4UB_V2F), 12);
        assert_eq!(s(GL_C4UB_V3F), 16);
        assert_eq!(s(GL_C3F_V3F), 24);
        assert_eq!(s(GL_N3F_V3F), 24);
        assert_eq!(s(GL_C4F_N3F_V3F), 40);
        assert_eq!(s(GL_T2F_V3F), 20);
        assert_eq!(s(GL_T4F_V4F), 32);
        assert_eq!(s(GL_T2F_C4UB_V3F), 24);
        assert_eq!(s(GL_T2F_C3F_V3F), 32);
        assert_eq!(s(GL_T2F_N3F_V3F), 32);
        assert_eq!(s(GL_T2F_C4F_N3F_V3F), 48);
        assert_eq!(s(GL_T4F_C4F_N3F_V4F), 60);
        let l = InterleavedLayout::from_gl(GL_T4F_C4F_N3F_V4F).unwrap();
        assert_eq!((l.color_offset, l.normal_offset, l.vertex_offset), (16, 32, 44));
        assert_eq!(InterleavedLayout::from_gl(GL_FLOAT), Err(GlError::InvalidEnum));
    }
}
