//! Spring characteristics (the paper's Figure 21): a slow triangle for each combination of
//! open paths, and the spring rate between two displacements.

use super::{CharacteriseError, Paths};
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::Strut;

/// A spring characteristic: force against displacement, without friction.
#[derive(Debug, Clone, PartialEq)]
pub struct SpringCurve {
    /// Which paths are open.
    pub paths: Paths,
    /// Displacement, m.
    pub displacement_m: Vec<f64>,
    /// Force without friction, `-A (p_strut - p_atm)`, N.
    pub force_n: Vec<f64>,
}

/// Spring characteristics: a triangle from 0 to `-amplitude`, to `+amplitude` and back at
/// `speed` (m/s, slow: quasi-static), for each combination of open paths, with the valves
/// open at damping current 0. With every valve blocked only the oil is compressed, which allows
/// a fraction of a millimetre: that characteristic's amplitude is limited to 80 % of the
/// extension that would bring the strut pressure to zero.
pub fn spring(
    strut: &Strut,
    amplitude: f64,
    speed: f64,
    dt: f64,
) -> Result<Vec<SpringCurve>, CharacteriseError> {
    let mut out = Vec::new();
    for &paths in Paths::all(strut.accumulators()) {
        let (i1, i2) = paths.currents(strut, 0.0);
        let a = if paths == Paths::None {
            use hydrostrut::strut::{StrutInput, StrutModel};
            let rest = StrutInput {
                current_1_a: i1,
                current_2_a: i2,
                ..StrutInput::default()
            };
            let (_, o) = strut
                .start(0.0, &rest)
                .map_err(|error| CharacteriseError::Step {
                    what: "spring characteristic at rest".into(),
                    error,
                })?;
            amplitude
                .min(0.8 * o.p_strut_pa * strut.strut_side_compliance_m3_pa() / strut.area_m2())
        } else {
            amplitude
        };
        let series = signal::triangle(a, speed.min(a / 4.0), 1.0, dt, i1, Some(i2))?;
        let rows = simulate_collect(strut, &series).map_err(|error| CharacteriseError::Step {
            what: format!(
                "spring characteristic `{}`",
                paths.label(strut.accumulators())
            ),
            error,
        })?;
        out.push(SpringCurve {
            paths,
            displacement_m: rows.iter().map(|o| o.displacement_m).collect(),
            force_n: rows.iter().map(|o| o.force_n - o.friction_n).collect(),
        });
    }
    Ok(out)
}

/// The spring rate of a characteristic between two displacements on the compression stroke,
/// N/m (positive: the force grows in compression).
pub fn spring_rate(curve: &SpringCurve, x_a: f64, x_b: f64) -> Option<f64> {
    let at = |x: f64| {
        let k = curve.displacement_m.iter().position(|&d| d <= x)?;
        Some(curve.force_n[k])
    };
    Some((at(x_b)? - at(x_a)?) / (x_b - x_a))
}
