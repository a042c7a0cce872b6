//! The full vehicle at rest: each corner's strut levelled for the load it carries (the body's
//! weight split between the axles by the lever rule, half to each side), as the quarter car's
//! corner is ([`crate::level`]); or four linear elements carrying those loads at ride height.

use super::kinematics::FullData;
use super::model::FullVehicle;
use crate::error::VehicleError;
use crate::level::{level, LevelReport};
use crate::params::Leveling;
use crate::suspension::LinearSuspension;
use hydrostrut::strut::{Strut, StrutParams};

/// The vehicle on four struts of `params`, each levelled by `mode` for its corner's load, and
/// the corners' reports (front left, front right, rear left, rear right).
pub fn level_struts(
    params: &StrutParams,
    data: FullData,
    mode: Leveling,
    dt_s: f64,
) -> Result<(FullVehicle<Strut>, [LevelReport; 4]), VehicleError> {
    let mut corners: Vec<crate::level::Leveled> = Vec::with_capacity(4);
    for k in 0..4 {
        let corner = data.corner_data(k);
        // a corner that carries what an earlier one carries (the left and right of an axle)
        // is levelled as that one is
        let same = (0..k).find(|&j| data.corner_data(j) == corner);
        let l = match same {
            Some(j) => corners[j].clone(),
            None => level(params, corner, mode).map_err(|e| {
                VehicleError::Level(format!("{}: {e}", super::kinematics::CORNERS[k]))
            })?,
        };
        corners.push(l);
    }
    let reports = std::array::from_fn(|k| corners[k].report.clone());
    let offsets_m = std::array::from_fn(|k| corners[k].offset_m);
    let mut it = corners.into_iter().map(|l| l.strut);
    let elements = std::array::from_fn(|_| it.next().expect("four corners"));
    Ok((
        FullVehicle {
            elements,
            data,
            offsets_m,
            dt_s,
            speed_m_s: 0.0,
        },
        reports,
    ))
}

/// The vehicle on linear springs of rate `k` (N/m) and dampers `c` (N s/m) per corner, each
/// carrying its corner's static load at ride height.
pub fn linear(
    data: FullData,
    k: [f64; 4],
    c: [f64; 4],
    dt_s: f64,
) -> FullVehicle<LinearSuspension> {
    let g = data.body.gravity_m_s2;
    let ride = data.stroke.ride_height_m;
    FullVehicle {
        elements: std::array::from_fn(|n| LinearSuspension {
            stiffness_n_m: k[n],
            damping_n_s_m: c[n],
            reference_m: ride,
            reference_force_n: -data.corner_sprung_mass_kg(n) * g / data.motion_ratio,
        }),
        data,
        offsets_m: [0.0; 4],
        dt_s,
        speed_m_s: 0.0,
    }
}
