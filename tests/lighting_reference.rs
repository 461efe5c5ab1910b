//! The lighting equation checked against an independent f64 evaluation.
//!
//! `reference` below is written from the GL 2.1 spec (§2.14.1) and shares no
//! code with `fixedgl::lighting`. Two tests use it:
//! - `per_vertex_colours_match_the_f64_equation`: 200 000 random
//!   configurations (all eight lights, every light kind, both viewer models,
//!   two-sided, separate specular, every colour-material mode, random
//!   materials, normals and positions; fixed seed, our own xorshift PRNG —
//!   no dependency needed for that): every channel of the production
//!   per-vertex colour is within 0.5/255 of the f64 value (both clamped to
//!   [0, 1]). `LightingSetup::shade` runs the batch code (a block of one
//!   vertex: the vectorized loops and the polynomial powers). Inputs within a hair of a discontinuity of the equation are
//!   counted and skipped (see `near_discontinuity`): there the f32 and the f64
//!   evaluation can legitimately fall on different sides.
//! - `phong_fragments_follow_the_interpolated_normal`: a large triangle drawn
//!   through the core API with glShadeModel(GL_PHONG_WIN): every pixel equals
//!   the f64 equation at that pixel's interpolated normal and position
//!   (within 1/255), and the same triangle with Gouraud shading misses the
//!   highlight.

use fixedgl::context::{Context, Visual};
use fixedgl::enums::{Capability, Face, PrimitiveMode, ShadeModel};
use fixedgl::framebuffer::{ColorFormat, ColorLayout};
use fixedgl::lighting::LightingSetup;
use fixedgl::state::lighting::{ColorMaterialMode, Light, LightParam, LightingState, Material, MaterialParam, LightModelParam};
use glam::{DVec3, Vec3, Vec4};

// ---------------------------------------------------------------- reference

type D3 = [f64; 3];

fn dot(a: D3, b: D3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn sub(a: D3, b: D3) -> D3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: D3, b: D3) -> D3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn len(a: D3) -> f64 {
    dot(a, a).sqrt()
}
fn unit(a: D3) -> D3 {
    let l = len(a);
    if l == 0.0 {
        [0.0; 3]
    } else {
        [a[0] / l, a[1] / l, a[2] / l]
    }
}
fn d4(v: Vec4) -> [f64; 4] {
    v.as_dvec4().to_array()
}

/// The spec's equation for one face with normal `n` at eye point `p`:
/// (primary RGBA, secondary RGB), clamped.
fn reference(state: &LightingState, enabled: &[bool; 8], m: &Material, p: D3, n: D3) -> ([f64; 4], [f64; 3]) {
    let e = d4(m.emission);
    let a = d4(m.ambient);
    let d = d4(m.diffuse);
    let s = d4(m.specular);
    let acs = d4(state.model.ambient);
    let mut primary = [0.0; 3];
    let mut secondary = [0.0; 3];
    for c in 0..3 {
        primary[c] = e[c] + a[c] * acs[c];
    }
    for (i, l) in state.lights.iter().enumerate() {
        if !enabled[i] {
            continue;
        }
        let pos = d4(l.position);
        // VP: from the vertex to the light (directional: the light's direction).
        let (vp, dist) = if pos[3] != 0.0 {
            let lp = [pos[0] / pos[3], pos[1] / pos[3], pos[2] / pos[3]];
            let v = sub(lp, p);
            (unit(v), len(v))
        } else {
            (unit([pos[0], pos[1], pos[2]]), 0.0)
        };
        let k = l.attenuation.map(|x| x as f64);
        let att = if pos[3] != 0.0 { 1.0 / (k[0] + k[1] * dist + k[2] * dist * dist) } else { 1.0 };
        let spot = if l.spot_cutoff == 180.0 {
            1.0
        } else {
            let sd = unit(l.spot_direction.as_dvec3().to_array());
            let cos = dot([-vp[0], -vp[1], -vp[2]], sd).max(0.0);
            let cutoff = if l.spot_cutoff == 90.0 { 0.0 } else { (l.spot_cutoff as f64).to_radians().cos() };
            if cos >= cutoff {
                cos.powf(l.spot_exponent as f64)
            } else {
                0.0
            }
        };
        let n_vp = dot(n, vp);
        let eye_dir = if state.model.local_viewer { unit([-p[0], -p[1], -p[2]]) } else { [0.0, 0.0, 1.0] };
        let h = unit(add(vp, eye_dir));
        let f = if n_vp > 0.0 { 1.0 } else { 0.0 };
        let spec_power = f * dot(n, h).max(0.0).powf(m.shininess as f64);
        let (la, ld, ls) = (d4(l.ambient), d4(l.diffuse), d4(l.specular));
        for c in 0..3 {
            primary[c] += att * spot * (a[c] * la[c] + n_vp.max(0.0) * d[c] * ld[c]);
            secondary[c] += att * spot * spec_power * s[c] * ls[c];
        }
    }
    let clamp = |x: f64| x.clamp(0.0, 1.0);
    if state.model.separate_specular {
        ([clamp(primary[0]), clamp(primary[1]), clamp(primary[2]), clamp(d[3])], secondary.map(clamp))
    } else {
        let sum = [primary[0] + secondary[0], primary[1] + secondary[1], primary[2] + secondary[2]];
        ([clamp(sum[0]), clamp(sum[1]), clamp(sum[2]), clamp(d[3])], [0.0; 3])
    }
}

/// Whether a face at `p` with normal `n` lies within `eps` of a jump of the
/// equation: n·VP = 0 (f_i switches specular on), the spot cone's edge,
/// or a power x^y with y < 1 at x ≈ 0 (infinitely steep there).
fn near_discontinuity(state: &LightingState, enabled: &[bool; 8], m: &Material, p: D3, n: D3) -> bool {
    let eps = 2e-5;
    if n == [0.0; 3] {
        return false; // every n· product is exactly 0 in both evaluations
    }
    for (i, l) in state.lights.iter().enumerate() {
        if !enabled[i] {
            continue;
        }
        let pos = d4(l.position);
        let vp = if pos[3] != 0.0 {
            unit(sub([pos[0] / pos[3], pos[1] / pos[3], pos[2] / pos[3]], p))
        } else {
            unit([pos[0], pos[1], pos[2]])
        };
        if dot(n, vp).abs() < eps {
            return true;
        }
        if l.spot_cutoff != 180.0 {
            let sd = unit(l.spot_direction.as_dvec3().to_array());
            let cos = dot([-vp[0], -vp[1], -vp[2]], sd);
            let cutoff = if l.spot_cutoff == 90.0 { 0.0 } else { (l.spot_cutoff as f64).to_radians().cos() };
            if (cos - cutoff).abs() < eps || (cos.abs() < 1e-3 && l.spot_exponent < 1.0) {
                return true;
            }
        }
        let eye_dir = if state.model.local_viewer { unit([-p[0], -p[1], -p[2]]) } else { [0.0, 0.0, 1.0] };
        let h = unit(add(vp, eye_dir));
        if dot(n, h).abs() < 1e-3 && m.shininess < 1.0 {
            return true;
        }
    }
    false
}

// ---------------------------------------------------------------- random input

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    fn chance(&mut self, p: f32) -> bool {
        self.unit() < p
    }
    fn color(&mut self) -> Vec4 {
        Vec4::new(self.unit(), self.unit(), self.unit(), self.unit())
    }
    fn dir(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(self.range(-1.0, 1.0), self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            if v.length_squared() > 1e-4 && v.length_squared() <= 1.0 {
                return v.normalize();
            }
        }
    }
    fn exponent(&mut self) -> f32 {
        match self.next() % 8 {
            0 => 0.0,
            1 => 128.0,
            _ => self.range(0.0, 128.0),
        }
    }
}

fn random_light(r: &mut Rng) -> Light {
    let mut l = Light::initial(1);
    l.ambient = r.color() * 0.3;
    l.diffuse = r.color() * 0.6;
    l.specular = if r.chance(0.2) { Vec4::ZERO } else { r.color() * 0.6 };
    let positional = r.chance(0.6);
    l.position = if positional {
        (Vec3::new(r.range(-6.0, 6.0), r.range(-6.0, 6.0), r.range(-8.0, 4.0))).extend(1.0)
    } else {
        r.dir().extend(0.0)
    };
    if r.chance(0.5) {
        l.spot_cutoff = if r.chance(0.1) { 90.0 } else { r.range(0.0, 90.0) };
        l.spot_exponent = r.exponent();
        l.spot_direction = r.dir() * r.range(0.2, 3.0);
    }
    if positional && r.chance(0.6) {
        l.attenuation = [r.range(0.2, 1.5), r.range(0.0, 0.5), r.range(0.0, 0.2)];
    }
    l
}

fn random_material(r: &mut Rng) -> Material {
    Material {
        ambient: r.color(),
        diffuse: r.color(),
        specular: if r.chance(0.15) { Vec4::ZERO } else { r.color() },
        emission: r.color() * 0.3,
        shininess: r.exponent(),
        color_indexes: [0.0, 1.0, 1.0],
    }
}

const FACES: [Face; 3] = [Face::Front, Face::Back, Face::FrontAndBack];
const MODES: [ColorMaterialMode; 5] = [
    ColorMaterialMode::Emission,
    ColorMaterialMode::Ambient,
    ColorMaterialMode::Diffuse,
    ColorMaterialMode::Specular,
    ColorMaterialMode::AmbientAndDiffuse,
];

#[test]
fn per_vertex_colours_match_the_f64_equation() {
    const SAMPLES: usize = 200_000;
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    let mut worst = (0.0f64, String::new());
    let mut skipped = 0usize;
    let mut checked_channels = 0usize;
    for sample in 0..SAMPLES {
        let mut state = LightingState::default();
        let mut enabled = [false; 8];
        for i in 0..8 {
            enabled[i] = r.chance(0.5);
            state.lights[i] = random_light(&mut r);
        }
        state.materials = [random_material(&mut r), random_material(&mut r)];
        state.model.ambient = r.color() * 0.4;
        state.model.local_viewer = r.chance(0.5);
        state.model.two_side = r.chance(0.5);
        state.model.separate_specular = r.chance(0.5);
        let color_material = r.chance(0.4).then(|| (FACES[(r.next() % 3) as usize], MODES[(r.next() % 5) as usize]));
        let color = r.color();
        let p = Vec3::new(r.range(-3.0, 3.0), r.range(-3.0, 3.0), r.range(-9.0, -1.0));
        let n = match r.next() % 10 {
            0 => Vec3::ZERO,
            1 => r.dir() * r.range(0.3, 2.0), // a normal GL_NORMALIZE was not asked to fix
            _ => r.dir(),
        };

        let setup = LightingSetup::new(&state, enabled, color_material);
        let got = setup.shade(&state.materials, p, n, color);

        // The reference's own view of the materials: colour material applied.
        let mut mats = state.materials;
        if let Some((face, mode)) = color_material {
            for f in 0..2 {
                let applies = matches!((face, f), (Face::FrontAndBack, _) | (Face::Front, 0) | (Face::Back, 1));
                if applies {
                    mode.apply(&mut mats[f], color);
                }
            }
        }
        let (pd, nd) = (p.as_dvec3().to_array(), n.as_dvec3().to_array());
        let neg = (-DVec3::from(nd)).to_array();
        let mut faces = vec![(0usize, nd, got.front, got.front_specular)];
        if state.model.two_side {
            faces.push((1, neg, got.back, got.back_specular));
        }
        for (f, normal, primary, secondary) in faces {
            if near_discontinuity(&state, &enabled, &mats[f], pd, normal) {
                skipped += 1;
                continue;
            }
            let (want_p, want_s) = reference(&state, &enabled, &mats[f], pd, normal);
            let got_p = d4(primary);
            let got_s = d4(secondary);
            for c in 0..4 {
                assert!(got_p[c].is_finite(), "sample {sample}: non-finite colour {primary:?}");
                let err = (got_p[c] - want_p[c]).abs();
                checked_channels += 1;
                if err > worst.0 {
                    worst = (err, format!("sample {sample} face {f} primary[{c}]: got {} want {}", got_p[c], want_p[c]));
                }
            }
            for c in 0..3 {
                let err = (got_s[c] - want_s[c]).abs();
                checked_channels += 1;
                if err > worst.0 {
                    worst = (err, format!("sample {sample} face {f} secondary[{c}]: got {} want {}", got_s[c], want_s[c]));
                }
            }
        }
    }
    println!(
        "lighting property test: {SAMPLES} samples, {checked_channels} channels checked, {skipped} faces skipped near a discontinuity; \
         worst error {:.3e} = {:.5}/255 ({})",
        worst.0,
        worst.0 * 255.0,
        worst.1
    );
    assert!(worst.0 <= 0.5 / 255.0, "worst error {} /255: {}", worst.0 * 255.0, worst.1);
    assert!(skipped < SAMPLES / 100, "too many samples skipped: {skipped}");
}

#[test]
fn degenerate_inputs_give_finite_colours() {
    let mut state = LightingState::default();
    let mut l = Light::initial(0);
    l.position = Vec4::new(0.0, 0.0, -2.0, 1.0);
    l.attenuation = [0.0, 0.0, 0.0];
    l.spot_cutoff = 30.0;
    state.lights[0] = l;
    let mut d = Light::initial(1);
    d.position = Vec4::new(0.0, 0.0, -1.0, 0.0); // l = −v for the infinite viewer: h = 0
    d.specular = Vec4::ONE;
    state.lights[1] = d;
    state.materials = [Material { specular: Vec4::ONE, shininess: 0.0, ..Material::default() }; 2];
    for local in [false, true] {
        state.model.local_viewer = local;
        state.model.two_side = true;
        let setup = LightingSetup::new(&state, [true, true, false, false, false, false, false, false], None);
        for (p, n) in [
            (Vec3::new(0.0, 0.0, -2.0), Vec3::Z),  // light at the vertex, zero attenuation
            (Vec3::new(0.0, 0.0, -2.0), Vec3::ZERO), // and a zero normal
            (Vec3::new(0.0, 0.0, -3.0), Vec3::X),  // n·h = 0 with shininess 0
            (Vec3::ZERO, -Vec3::Z),
        ] {
            let s = setup.shade(&state.materials, p, n, Vec4::ONE);
            for v in [s.front, s.back, s.front_specular, s.back_specular] {
                assert!(v.is_finite() && v.min_element() >= 0.0 && v.max_element() <= 1.0, "{p:?} {n:?}: {s:?}");
            }
        }
    }
}

// ---------------------------------------------------------------- Phong

const W: usize = 96;
const H: usize = 96;

/// Draws the test triangle with `model` and returns the RGBA pixels.
fn draw_triangle(model: ShadeModel) -> Vec<[u8; 4]> {
    let visual = Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 8, accum_bits: 0 };
    let mut ctx = Context::new(visual);
    let layout = ColorLayout { format: ColorFormat::Rgba, width: W, height: H, row_length: W, y_up: true };
    assert!(ctx.attach_drawable(Box::new(vec![0u8; W * H * 4]), layout));
    // Eye = object = window coordinates: ortho over the window.
    ctx.matrix_mode(fixedgl::enums::MatrixMode::Projection).unwrap();
    ctx.ortho(0.0, W as f64, 0.0, H as f64, -100.0, 100.0).unwrap();
    ctx.matrix_mode(fixedgl::enums::MatrixMode::Modelview).unwrap();
    ctx.set_capability(Capability::Lighting, true).unwrap();
    ctx.set_capability(Capability::Light0, true).unwrap();
    ctx.light(fixedgl::consts::GL_LIGHT0, LightParam::Position, &[0.0, 0.0, 1.0, 0.0]).unwrap();
    ctx.material(Face::FrontAndBack, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]).unwrap();
    ctx.material(Face::FrontAndBack, MaterialParam::Diffuse, &[0.3, 0.2, 0.5, 1.0]).unwrap();
    ctx.material(Face::FrontAndBack, MaterialParam::Shininess, &[80.0]).unwrap();
    ctx.light_model(LightModelParam::LocalViewer, &[0.0]).unwrap();
    ctx.shade_model(model).unwrap();
    ctx.begin(PrimitiveMode::Triangles).unwrap();
    for (pos, n) in TRIANGLE {
        ctx.normal(Vec3::from(n)).unwrap();
        ctx.vertex(Vec4::new(pos[0], pos[1], 0.0, 1.0)).unwrap();
    }
    ctx.end().unwrap();
    ctx.finish().unwrap();
    let fb = ctx.framebuffer.get().unwrap();
    (0..H).flat_map(|y| (0..W).map(move |x| (x, y))).map(|(x, y)| fb.read_rgba(x, y)).collect()
}

/// A large triangle whose vertex normals lean outwards (like a patch of a
/// sphere): n·h at the vertices is ≈ 0.7, so 0.7^80 ≈ 0 there and Gouraud
/// shows no highlight; the interpolated normal is near +z inside.
const TRIANGLE: [([f32; 2], [f32; 3]); 3] = [
    ([4.3, 5.1], [-0.6, -0.5, 0.62]),
    ([91.7, 8.4], [0.6, -0.45, 0.66]),
    ([45.2, 90.6], [0.05, 0.7, 0.71]),
];

#[test]
fn phong_fragments_follow_the_interpolated_normal() {
    let phong = draw_triangle(ShadeModel::PhongWin);
    let gouraud = draw_triangle(ShadeModel::Smooth);
    let mut state = LightingState::default();
    state.materials[0].specular = Vec4::ONE;
    state.materials[0].diffuse = Vec4::new(0.3, 0.2, 0.5, 1.0);
    state.materials[0].shininess = 80.0;
    let enabled = [true, false, false, false, false, false, false, false];
    let p: Vec<[f64; 2]> = TRIANGLE.iter().map(|(p, _)| [p[0] as f64, p[1] as f64]).collect();
    let area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
    let (mut covered, mut worst, mut peak_phong, mut peak_gouraud) = (0usize, 0i32, 0u8, 0u8);
    for y in 0..H {
        for x in 0..W {
            let got = phong[y * W + x];
            peak_phong = peak_phong.max(got[1]);
            peak_gouraud = peak_gouraud.max(gouraud[y * W + x][1]);
            let (cx, cy) = (x as f64 + 0.5, y as f64 + 0.5);
            let b1 = ((cx - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (cy - p[0][1])) / area;
            let b2 = ((p[1][0] - p[0][0]) * (cy - p[0][1]) - (cx - p[0][0]) * (p[1][1] - p[0][1])) / area;
            let b0 = 1.0 - b1 - b2;
            // Only pixel centres well inside: the coverage rule is not what is tested here.
            if b0.min(b1).min(b2) < 0.02 {
                continue;
            }
            assert!(got[3] == 255, "({x},{y}) inside the triangle not drawn: {got:?}");
            covered += 1;
            let mut n = [0.0; 3];
            for (k, b) in [b0, b1, b2].into_iter().enumerate() {
                for c in 0..3 {
                    n[c] += b * TRIANGLE[k].1[c] as f64;
                }
            }
            let (want, _) = reference(&state, &enabled, &state.materials[0], [cx, cy, 0.0], unit(n));
            for c in 0..3 {
                let err = (got[c] as f64 - want[c] * 255.0).abs();
                worst = worst.max(err.ceil() as i32);
                assert!(err <= 1.0, "({x},{y}) channel {c}: got {} want {:.3}", got[c], want[c] * 255.0);
            }
        }
    }
    println!("phong: {covered} pixels checked, worst |8-bit − 255·f64| ≤ {worst}; peak green Phong {peak_phong}, Gouraud {peak_gouraud}");
    assert!(covered > 2000);
    // The highlight (white, so green ≈ 255) is there with Phong and missed by Gouraud.
    assert!(peak_phong >= 250, "Phong peak {peak_phong}");
    assert!(peak_gouraud < 120, "Gouraud peak {peak_gouraud}");
}
