//! The time history of a run: one table of column names, units and meanings, read by the CSV
//! writer, the plots and the Python bindings.

use crate::run::Record;

macro_rules! columns {
    ($( $name:ident, $unit:literal, $doc:literal, |$r:ident| $value:expr; )*) => {
        /// Name, unit and meaning of each history column, in CSV order.
        pub const HISTORY_COLUMNS: &[(&str, &str, &str)] = &[ $( (stringify!($name), $unit, $doc), )* ];

        /// The values of one record in the order of [`HISTORY_COLUMNS`].
        pub fn values(r: &Record) -> [f64; HISTORY_COLUMNS.len()] {
            [ $( { let $r = r; $value }, )* ]
        }
    };
}

fn strut(r: &Record, f: impl Fn(&hydrostrut::strut::StepOutput) -> f64) -> f64 {
    r.out.element.strut.as_ref().map_or(f64::NAN, f)
}

columns! {
    time_s, "s", "simulated time", |r| r.out.time_s;
    road_m, "m", "road height under the tyre, from its height at the start", |r| r.out.road.0;
    road_velocity_m_s, "m/s", "rate of the road height under the tyre", |r| r.out.road.1;
    body_m, "m", "body position, up from rest", |r| r.out.body[0];
    body_velocity_m_s, "m/s", "body velocity, up positive", |r| r.out.body[1];
    body_acceleration_m_s2, "m/s2", "body acceleration, up positive", |r| r.out.body[2];
    weighted_acceleration_m_s2, "m/s2", "body acceleration weighted by ISO 2631-1 W_k", |r| r.weighted_m_s2;
    wheel_m, "m", "wheel position, up from rest", |r| r.out.wheel[0];
    wheel_velocity_m_s, "m/s", "wheel velocity, up positive", |r| r.out.wheel[1];
    wheel_acceleration_m_s2, "m/s2", "wheel acceleration, up positive", |r| r.out.wheel[2];
    travel_m, "m", "strut travel from ride height, negative in compression", |r| r.out.travel_m;
    strut_displacement_m, "m", "strut displacement as the strut model sees it", |r| r.out.strut_displacement_m;
    strut_velocity_m_s, "m/s", "strut velocity, negative in compression", |r| r.out.strut_velocity_m_s;
    strut_force_n, "N", "strut force, negative when it resists compression", |r| r.out.element.force_n;
    stop_force_n, "N", "end-stop force (strut sign convention)", |r| r.out.stop.force_n;
    tyre_force_n, "N", "vertical tyre force on the wheel (0 off the ground)", |r| r.out.tyre.force_n;
    current_cmd_1_a, "A", "physical current commanded to valve 1", |r| r.out.current_cmd_a[0];
    current_cmd_2_a, "A", "physical current commanded to valve 2", |r| r.out.current_cmd_a[1];
    current_eff_1_a, "A", "effective current of valve 1 after its lag (physical, as commanded)", |r| strut(r, |s| s.current_eff_1_a);
    current_eff_2_a, "A", "effective current of valve 2 after its lag (physical, as commanded)", |r| strut(r, |s| s.current_eff_2_a);
    p_gas_1_pa, "Pa", "gas pressure of accumulator 1, absolute", |r| strut(r, |s| s.p_gas_1_pa);
    p_gas_2_pa, "Pa", "gas pressure of accumulator 2, absolute", |r| strut(r, |s| s.p_gas_2_pa);
    t_gas_1_k, "K", "gas temperature of accumulator 1", |r| strut(r, |s| s.t_gas_1_k);
    t_gas_2_k, "K", "gas temperature of accumulator 2", |r| strut(r, |s| s.t_gas_2_k);
    spring_state, "-", "spring state commanded: 0 both, 1 accumulator 1 alone, 2 accumulator 2 alone, 3 locked", |r| r.spring_state as u8 as f64;
    handling, "-", "the handling signal the switch reads", |r| r.handling;
}
