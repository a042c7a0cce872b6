//! The linearised full vehicle's modes: with each corner's element linearised to a spring rate
//! `k` and a damping rate `c` (for the strut: [`crate::transmissibility::linearise`]) and
//! linear tyres, the equations of [`super::model`] are
//!
//! ```text
//! M q'' + C q' + K q = 0,   K = -dQ/dq,   C = -dQ/dq'
//! ```
//!
//! The ride modes hold the lateral motion: the lateral links rigid and the axles held sideways
//! (a tyre at rest is stiff sideways), so the body rolls about its roll axis, `M_phi = I_x +
//! m_s h'^2`, and the weight's moment about that axis softens it (`-m_s g h'` in `K`).
//!
//! `K` and `C` are taken from the model's own kinematics and generalised forces
//! ([`FullData::generalised`], [`FullData::travel`], [`FullData::wheel_height`]) by central
//! differences (exact to rounding: the kinematics are linear). The eigenvalues `lambda` of the
//! first-order system give each mode's natural frequency `|lambda| / 2 pi` and damping ratio
//! `-Re(lambda) / |lambda|`; its shape (by inverse iteration) names it by the coordinate that
//! carries most of its kinetic energy: body heave, pitch, roll; axle hop (heave) and tramp
//! (roll). Two axles alike (the same load on the same struts and tyres) share their hop modes,
//! and their tramp modes, equally: such a pair is named by how the axles move, together
//! ([`HOP_IN_PHASE`], with the body's heave; [`TRAMP_IN_PHASE`], with its roll) or against
//! each other (with its pitch), not by an axle, which rounding would choose.

use super::kinematics::{FullData, DOF};
use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

/// The coordinates' names, in the model's order.
pub const COORDINATES: [&str; DOF] = [
    "body heave",
    "body pitch",
    "body roll",
    "front axle hop",
    "front axle tramp",
    "rear axle hop",
    "rear axle tramp",
];

/// A pair of hop modes shared by both axles: the axles hop together.
pub const HOP_IN_PHASE: &str = "axle hop, in phase";
/// ... and against each other.
pub const HOP_ANTI_PHASE: &str = "axle hop, anti-phase";
/// A pair of tramp modes shared by both axles: the axles tramp together.
pub const TRAMP_IN_PHASE: &str = "axle tramp, in phase";
/// ... and against each other.
pub const TRAMP_ANTI_PHASE: &str = "axle tramp, anti-phase";

/// The smallest ratio of the lesser to the greater axle's energy share at which a mode counts
/// as shared by both axles.
const SHARED: f64 = 0.5;

/// One mode of the linearised vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// The coordinate carrying most of the mode's kinetic energy (see [`COORDINATES`]; each
    /// coordinate names one mode), or for a pair of axle modes both axles share, how the axles
    /// move ([`HOP_IN_PHASE`], [`HOP_ANTI_PHASE`], [`TRAMP_IN_PHASE`], [`TRAMP_ANTI_PHASE`]).
    pub name: &'static str,
    /// Undamped natural frequency `|lambda| / 2 pi`, Hz.
    pub frequency_hz: f64,
    /// Damping ratio `-Re(lambda) / |lambda|`.
    pub damping_ratio: f64,
    /// Share of the mode's kinetic energy in each coordinate (sums to 1).
    pub energy_share: [f64; DOF],
}

/// The matrices `K` and `C` of the linearised vehicle with element rates `k` (N/m) and
/// damping `c` (N s/m) per corner, row-major.
pub fn stiffness_damping(
    data: &FullData,
    k: [f64; 4],
    c: [f64; 4],
) -> ([[f64; DOF]; DOF], [[f64; DOF]; DOF]) {
    let (kt, ct) = (data.tyre.stiffness_n_m, data.tyre.damping_n_s_m);
    // the forces' changes from rest: elements k u + c u', tyres -k_t w - c_t w' (rest's
    // forces and gravity cancel in the differences)
    let q_of = |q: &[f64; DOF], qd: &[f64; DOF]| {
        let (u, ud) = (data.travel(q), data.travel(qd));
        let (w, wd) = (data.wheel_height(q), data.wheel_height(qd));
        let f: [f64; 4] = std::array::from_fn(|n| k[n] * u[n] + c[n] * ud[n]);
        let ft: [f64; 4] = std::array::from_fn(|n| -kt * w[n] - ct * wd[n]);
        data.generalised(q, &f, &ft)
    };
    let mut kk = [[0.0; DOF]; DOF];
    let mut cc = [[0.0; DOF]; DOF];
    let e = 1e-6;
    for j in 0..DOF {
        let mut p = [0.0; DOF];
        p[j] = e;
        let mut n = [0.0; DOF];
        n[j] = -e;
        let z = [0.0; DOF];
        let (qp, qn) = (q_of(&p, &z), q_of(&n, &z));
        let (vp, vn) = (q_of(&z, &p), q_of(&z, &n));
        for i in 0..DOF {
            kk[i][j] = -(qp[i] - qn[i]) / (2.0 * e);
            cc[i][j] = -(vp[i] - vn[i]) / (2.0 * e);
        }
    }
    (kk, cc)
}

/// The modes of the linearised vehicle, lowest frequency first (one per conjugate pair; an
/// overdamped mode gives two real eigenvalues, each reported).
///
/// Rates that are not finite give no modes (an empty list): the eigenvalue iteration would
/// not end on them.
pub fn modes(data: &FullData, k: [f64; 4], c: [f64; 4]) -> Vec<Mode> {
    let (kk, cc) = stiffness_damping(data, k, c);
    if kk.iter().chain(&cc).flatten().any(|x| !x.is_finite()) {
        return Vec::new();
    }
    let mut m = data.masses();
    // the links rigid, the axles held sideways: the body rolls about its roll axis
    let hp = data.roll_arm_m();
    m[2] += data.body.sprung_mass_kg * hp * hp;
    let n = 2 * DOF;
    let mut a = DMatrix::<f64>::zeros(n, n);
    for i in 0..DOF {
        a[(i, DOF + i)] = 1.0;
        for j in 0..DOF {
            a[(DOF + i, j)] = -kk[i][j] / m[i];
            a[(DOF + i, DOF + j)] = -cc[i][j] / m[i];
        }
    }
    let ac = a.map(|x| Complex::new(x, 0.0));
    // each mode, and whether its front and rear axle move together in hop and in tramp
    let (mut out, together): (Vec<Mode>, Vec<[bool; 2]>) = a
        .complex_eigenvalues()
        .iter()
        .filter(|l| l.im >= 0.0)
        .map(|&l| {
            let shape = shape(&ac, l);
            let ke: Vec<f64> = (0..DOF).map(|i| m[i] * shape[DOF + i].norm_sqr()).collect();
            let total: f64 = ke.iter().sum();
            let with = |i: usize, j: usize| (shape[DOF + i] * shape[DOF + j].conj()).re > 0.0;
            let mode = Mode {
                name: "",
                frequency_hz: l.norm() / (2.0 * std::f64::consts::PI),
                damping_ratio: -l.re / l.norm(),
                energy_share: std::array::from_fn(|i| ke[i] / total),
            };
            (mode, [with(3, 5), with(4, 6)])
        })
        .unzip();
    name_modes(&mut out);
    name_shared_axle_pairs(&mut out, &together);
    out.sort_by(|x, y| x.frequency_hz.total_cmp(&y.frequency_hz));
    out
}

/// Names each mode by a coordinate of its own: the largest energy share of all modes and
/// coordinates not yet named first (so that two modes alike in shape, the front and rear axles'
/// hop of equal axles, say, take one coordinate each). Modes beyond the coordinates (an
/// overdamped pair) take their largest share's name.
fn name_modes(modes: &mut [Mode]) {
    let mut named = vec![false; modes.len()];
    let mut taken = [false; DOF];
    loop {
        let mut best: Option<(usize, usize, f64)> = None;
        for (k, m) in modes.iter().enumerate().filter(|(k, _)| !named[*k]) {
            for i in (0..DOF).filter(|&i| !taken[i]) {
                if best.map_or(true, |b| m.energy_share[i] > b.2) {
                    best = Some((k, i, m.energy_share[i]));
                }
            }
        }
        let Some((k, i, _)) = best else { break };
        modes[k].name = COORDINATES[i];
        named[k] = true;
        taken[i] = true;
    }
    for (_, m) in modes.iter_mut().enumerate().filter(|(k, _)| !named[*k]) {
        let i = (0..DOF)
            .max_by(|&x, &y| m.energy_share[x].total_cmp(&m.energy_share[y]))
            .unwrap_or(0);
        m.name = COORDINATES[i];
    }
}

/// Renames a pair of axle modes (hop: coordinates 3 and 5; tramp: 4 and 6) that both axles
/// share ([`SHARED`]) by how the axles move in each, given by `together` (hop, tramp) per mode,
/// when one mode of the pair has them together and the other against each other.
fn name_shared_axle_pairs(modes: &mut [Mode], together: &[[bool; 2]]) {
    let pairs = [
        (3, 5, 0, HOP_IN_PHASE, HOP_ANTI_PHASE),
        (4, 6, 1, TRAMP_IN_PHASE, TRAMP_ANTI_PHASE),
    ];
    for (front, rear, which, in_phase, anti_phase) in pairs {
        let find = |name: &str| modes.iter().position(|m| m.name == name);
        let (Some(a), Some(b)) = (find(COORDINATES[front]), find(COORDINATES[rear])) else {
            continue;
        };
        let shared = |m: &Mode| {
            let (f, r) = (m.energy_share[front], m.energy_share[rear]);
            f.min(r) >= SHARED * f.max(r)
        };
        if !(shared(&modes[a]) && shared(&modes[b])) || together[a][which] == together[b][which] {
            continue;
        }
        for k in [a, b] {
            modes[k].name = if together[k][which] {
                in_phase
            } else {
                anti_phase
            };
        }
    }
}

/// The eigenvector of `a` for the eigenvalue `l`, by inverse iteration.
fn shape(a: &DMatrix<Complex<f64>>, l: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let shift = l + Complex::new(1e-9 * (1.0 + l.norm()), 1e-9 * (1.0 + l.norm()));
    let lu = (a - DMatrix::<Complex<f64>>::identity(n, n) * shift).lu();
    let mut x = DVector::from_element(n, Complex::new(1.0, 0.0));
    for _ in 0..4 {
        if let Some(y) = lu.solve(&x) {
            let s = y.norm();
            if s > 0.0 && s.is_finite() {
                x = y / Complex::new(s, 0.0);
            }
        }
    }
    x
}

/// Each corner's linearised strut: rate (N/m) and damping (N s/m), front left first.
pub type CornerRates = [(f64, f64); 4];

/// Each corner's linearised strut (rate N/m, damping N s/m) under `control` at `v_ref` (m/s,
/// [`crate::transmissibility::controller_rates`]) and the modes of the vehicle on them.
pub fn strut_modes(
    car: &super::FullVehicle<hydrostrut::strut::Strut>,
    control: &crate::control::ControlParams,
    v_ref: f64,
) -> Result<(Vec<Mode>, CornerRates), crate::VehicleError> {
    if !(v_ref.is_finite() && v_ref > 0.0 && v_ref <= 10.0) {
        return Err(crate::VehicleError::Other(format!(
            "reference velocity {v_ref} m/s: must be finite, positive and at most 10 m/s"
        )));
    }
    let mut rates = [(0.0, 0.0); 4];
    for (k, r) in rates.iter_mut().enumerate() {
        let x = car.offsets_m[k] + car.data.stroke.ride_height_m;
        *r = crate::transmissibility::controller_rates(&car.elements[k], x, control, v_ref)?;
        if !(r.0.is_finite() && r.1.is_finite()) {
            return Err(crate::VehicleError::Other(format!(
                "{}: the linearised strut's rate {} N/m and damping {} N s/m are not finite",
                super::CORNERS[k],
                r.0,
                r.1
            )));
        }
    }
    let m = modes(&car.data, rates.map(|r| r.0), rates.map(|r| r.1));
    Ok((m, rates))
}
