//! The columns of a full-vehicle time history: the body's, then one block per corner generated
//! from one table ([`CORNER_COLUMNS`]), each name prefixed by the corner (`front_left_travel_m`,
//! ...), so that a quantity added to the table reaches every corner.

use super::kinematics::CORNERS;
use super::model::{CornerOutput, FullOutput};

/// A body column: name, unit, meaning, and its value.
pub type BodyColumn = (
    &'static str,
    &'static str,
    &'static str,
    fn(&FullOutput) -> f64,
);

/// The body's columns: name, unit, meaning, value.
pub const BODY_COLUMNS: &[BodyColumn] = &[
    ("time_s", "s", "simulated time", |o| o.time_s),
    (
        "body_heave_m",
        "m",
        "body heave at the centre of gravity from rest, up positive",
        |o| o.q[0][0],
    ),
    (
        "body_pitch_rad",
        "rad",
        "body pitch from rest, nose down positive",
        |o| o.q[0][1],
    ),
    (
        "body_roll_rad",
        "rad",
        "body roll from rest, left side up positive",
        |o| o.q[0][2],
    ),
    (
        "body_heave_acceleration_m_s2",
        "m/s2",
        "vertical acceleration of the centre of gravity",
        |o| o.q[2][0],
    ),
    ("body_pitch_rate_rad_s", "rad/s", "body pitch rate", |o| {
        o.q[1][1]
    }),
    ("body_roll_rate_rad_s", "rad/s", "body roll rate", |o| {
        o.q[1][2]
    }),
    (
        "front_axle_roll_rad",
        "rad",
        "front axle roll from rest, left side up positive",
        |o| o.q[0][4],
    ),
    (
        "rear_axle_roll_rad",
        "rad",
        "rear axle roll from rest, left side up positive",
        |o| o.q[0][6],
    ),
    (
        "lateral_acceleration_m_s2",
        "m/s2",
        "lateral acceleration of the centre of gravity, left positive",
        |o| o.lateral_acceleration_m_s2,
    ),
    (
        "lateral_velocity_m_s",
        "m/s",
        "lateral velocity of the centre of gravity in the body's axes, left positive",
        |o| o.lateral.v_m_s,
    ),
    (
        "yaw_rate_rad_s",
        "rad/s",
        "yaw rate, anticlockwise seen from above positive",
        |o| o.lateral.r_rad_s,
    ),
    ("heading_rad", "rad", "heading from the start's", |o| {
        o.lateral.heading_rad
    }),
    (
        "x_m",
        "m",
        "position of the centre of gravity along the start's heading",
        |o| o.lateral.position_m[0],
    ),
    (
        "y_m",
        "m",
        "position of the centre of gravity left of the start's heading",
        |o| o.lateral.position_m[1],
    ),
    (
        "steer_rad",
        "rad",
        "front road wheels' steer over the step, left positive",
        |o| o.lateral.steer_rad,
    ),
    (
        "speed_m_s",
        "m/s",
        "forward speed (held, or driven by the tyres' longitudinal forces)",
        |o| o.lateral.u_m_s,
    ),
    (
        "longitudinal_acceleration_m_s2",
        "m/s2",
        "longitudinal acceleration of the centre of gravity in the body's axes, u' - v r, forward positive",
        |o| o.lateral.ud_m_s2 - o.lateral.v_m_s * o.lateral.r_rad_s,
    ),
];

/// One corner's column: name suffix, unit, meaning, and its value.
pub type CornerColumn = (
    &'static str,
    &'static str,
    &'static str,
    fn(&CornerOutput) -> f64,
);

/// The per-corner block: suffix, unit, meaning, value.
pub const CORNER_COLUMNS: &[CornerColumn] = &[
    ("road_m", "m", "road height under the tyre", |c| c.road.0),
    (
        "travel_m",
        "m",
        "strut travel from ride height, negative in compression",
        |c| c.travel_m,
    ),
    (
        "strut_velocity_m_s",
        "m/s",
        "strut velocity, negative in compression",
        |c| c.strut_velocity_m_s,
    ),
    (
        "strut_force_n",
        "N",
        "strut force, negative when it resists compression",
        |c| c.element.force_n,
    ),
    (
        "stop_force_n",
        "N",
        "end-stop force in the strut's sign convention",
        |c| c.stop.force_n,
    ),
    ("tyre_force_n", "N", "vertical tyre force", |c| {
        c.tyre.force_n
    }),
    (
        "side_force_n",
        "N",
        "tyre side force across the wheel (ISO-W: left positive)",
        |c| c.side_force_n,
    ),
    (
        "longitudinal_force_n",
        "N",
        "tyre longitudinal force along the wheel, driving positive (0 while the speed is held)",
        |c| c.longitudinal_force_n,
    ),
    (
        "slip_angle_rad",
        "rad",
        "tyre slip angle after its relaxation (ISO-W)",
        |c| c.slip_angle_rad,
    ),
    (
        "current_cmd_1_a",
        "A",
        "commanded current of valve 1",
        |c| c.current_cmd_a[0],
    ),
    (
        "current_cmd_2_a",
        "A",
        "commanded current of valve 2",
        |c| c.current_cmd_a[1],
    ),
    (
        "p_gas_1_pa",
        "Pa",
        "gas pressure of accumulator 1 (0 without a strut)",
        |c| c.element.strut.map_or(0.0, |s| s.p_gas_1_pa),
    ),
    (
        "p_gas_2_pa",
        "Pa",
        "gas pressure of accumulator 2 (0 without one)",
        |c| c.element.strut.map_or(0.0, |s| s.p_gas_2_pa),
    ),
];

/// Every column's name, in order.
pub fn column_names() -> Vec<String> {
    let mut out: Vec<String> = BODY_COLUMNS.iter().map(|c| c.0.to_string()).collect();
    for corner in CORNERS {
        out.extend(CORNER_COLUMNS.iter().map(|c| format!("{corner}_{}", c.0)));
    }
    out
}

/// Number of columns.
pub fn column_count() -> usize {
    BODY_COLUMNS.len() + CORNERS.len() * CORNER_COLUMNS.len()
}

/// The values of `o` in column order, written into `row` (cleared first).
pub fn values_into(o: &FullOutput, row: &mut Vec<f64>) {
    row.clear();
    row.extend(BODY_COLUMNS.iter().map(|col| (col.3)(o)));
    for c in &o.corners {
        row.extend(CORNER_COLUMNS.iter().map(|col| (col.3)(c)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_values_line_up_and_are_unique() {
        let names = column_names();
        assert_eq!(names.len(), column_count());
        let mut sorted = names.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), names.len());
        let o = FullOutput {
            time_s: 1.5,
            q: [[0.0; 7]; 3],
            corners: [CornerOutput::default(); 4],
            ..FullOutput::default()
        };
        let mut row = Vec::new();
        values_into(&o, &mut row);
        assert_eq!(row.len(), names.len());
        assert_eq!(row[0], 1.5);
        assert!(names.contains(&"rear_right_tyre_force_n".to_string()));
    }
}
