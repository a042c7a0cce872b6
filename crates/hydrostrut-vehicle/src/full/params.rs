//! The full vehicle's parameter table: the body and the two beam axles (name, unit, default,
//! bound, meaning and source, declared once with the core's [`hydrostrut::parameters!`]).
//!
//! Defaults: a Land Rover Defender 110 (`../shared/paper/VEHICLE.md`): the wheelbase is stated;
//! the sprung mass is the quarter car's 570 kg corner four times over; what no public source
//! gives (inertias, the track's exact value, the strut spacing, the axles' roll inertia) is an
//! assumption that names what it was taken from.

use hydrostrut::params::Bound;
use serde::{Deserialize, Serialize};

hydrostrut::parameters! {
    /// The sprung body: a rigid mass with heave, pitch and roll about its centre of gravity.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct BodyParams, keys BodyKeys {
        /// Sprung mass `m_s`.
        sprung_mass_kg: f64 = 2280.0, "kg", Bound::Within(1.0, 1e6),
            "sprung mass of the body",
            "assumption: four times the quarter car's 570 kg corner (the paper's 5.6 kN static strut force at a motion ratio of 1; VEHICLE.md); at the 3050 kg GVW less two 190 kg axles it would be 2670 kg";
        /// Pitch moment of inertia `I_y` about the centre of gravity.
        pitch_inertia_kg_m2: f64 = 4000.0, "kg m2", Bound::Within(1e-3, 1e8),
            "pitch moment of inertia of the body about its centre of gravity",
            "assumption: a dynamic index I_y / (m_s a b) of 0.9, typical of off-road vehicles, at a = b = 1.397 m";
        /// Roll moment of inertia `I_x` about the centre of gravity.
        roll_inertia_kg_m2: f64 = 1000.0, "kg m2", Bound::Within(1e-3, 1e8),
            "roll moment of inertia of the body about its centre of gravity",
            "assumption: a radius of gyration of 0.66 m (0.45 of the track), typical of a laden utility body";
        /// Distance `a` from the centre of gravity forward to the front axle.
        cg_to_front_axle_m: f64 = 1.397, "m", Bound::Within(1e-3, 100.0),
            "distance from the body's centre of gravity forward to the front axle",
            "assumption: the centre of gravity halfway along the wheelbase (a laden 110 is close to 50/50)";
        /// Wheelbase `L`.
        wheelbase_m: f64 = 2.794, "m", Bound::Within(1e-2, 100.0),
            "distance from the front axle to the rear axle",
            "stated: 110 in, Land Rover's naming convention (VEHICLE.md)";
        /// Height `h` of the body's centre of gravity above the ground at rest.
        cg_height_m: f64 = 0.85, "m", Bound::Within(1e-3, 10.0),
            "height of the body's centre of gravity above the ground at rest",
            "assumption: a laden Defender 110's body (the axles below it excluded), between published 0.75-0.95 m estimates of its class";
        /// Yaw moment of inertia `I_z` of the body about its centre of gravity.
        yaw_inertia_kg_m2: f64 = 4400.0, "kg m2", Bound::Within(1e-3, 1e8),
            "yaw moment of inertia of the body about its centre of gravity (the axles add theirs as point masses at the axles)",
            "assumption: the pitch inertia plus a tenth, as the body is about as long as it is high plus its width's share";
        /// Body width, for the lane change's cones and the plan view.
        width_m: f64 = 1.79, "m", Bound::Within(0.1, 10.0),
            "width of the body (mirrors excluded): the ISO 3888-1 lanes are scaled to it",
            "assumption: 1790 mm, Land Rover's published width of the Defender 110 (not in VEHICLE.md's sources)";
        /// Body length, for the cones and the plan view.
        length_m: f64 = 4.44, "m", Bound::Within(0.1, 50.0),
            "overall length of the body",
            "assumption: 4440 mm, a Defender 110 without its rear-mounted spare wheel";
        /// Front overhang: from the front axle forward to the body's front.
        front_overhang_m: f64 = 0.69, "m", Bound::Within(0.0, 20.0),
            "distance from the front axle forward to the body's front end",
            "assumption: about 690 mm (a Defender 110's bumper ahead of its front axle)";
        /// Gravitational acceleration `g`.
        gravity_m_s2: f64 = 9.80665, "m/s2", Bound::Within(0.0, 100.0),
            "gravitational acceleration",
            "standard gravity";
        /// Driver's seat, forward of the centre of gravity.
        driver_x_m: f64 = 0.45, "m", Bound::Within(-50.0, 50.0),
            "the driver's seat's position forward of the body's centre of gravity (ISO 2631-1 measured there)",
            "assumption: the front seats of a Defender 110 about 0.95 m behind the front axle";
        /// Driver's seat, left of the centre of gravity.
        driver_y_m: f64 = -0.37, "m", Bound::Within(-10.0, 10.0),
            "the driver's seat's position left of the body's centre line (negative: right, a right-hand drive)",
            "assumption: a right-hand-drive seat centre 0.37 m off the centre line";
        /// Seat surfaces' height above the centre of gravity.
        seat_height_m: f64 = 0.15, "m", Bound::Within(-5.0, 5.0),
            "height of the seats' surfaces above the body's centre of gravity (where ISO 2631-1 measures their fore-aft and lateral vibration)",
            "assumption: a Defender's seat cushion about 1.0 m above the ground, the centre of gravity at 0.85 m";
        /// Rear passenger's seat, forward of the centre of gravity.
        passenger_x_m: f64 = -0.5, "m", Bound::Within(-50.0, 50.0),
            "a rear passenger's seat's position forward of the body's centre of gravity",
            "assumption: the second row about 1.9 m behind the front axle (the objective of the 4S4's optimisation combined driver and rear passenger; VEHICLE.md)";
        /// Rear passenger's seat, left of the centre of gravity.
        passenger_y_m: f64 = 0.37, "m", Bound::Within(-10.0, 10.0),
            "a rear passenger's seat's position left of the body's centre line",
            "assumption: the left outer seat of the second row";
    }
}

hydrostrut::parameters! {
    /// A beam axle: a rigid mass with heave and roll, a wheel at each end, a strut on each
    /// side; an optional anti-roll bar between it and the body.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct AxleParams, keys AxleKeys {
        /// Mass `m_a`: the axle, its wheels and tyres, the struts' moving parts.
        mass_kg: f64 = 190.0, "kg", Bound::Within(0.1, 1e5),
            "mass of the beam axle with its wheels, tyres and the struts' rods",
            "assumption: twice the quarter car's 95 kg unsprung corner (half of Project Chrono's 207 kg Jeep front axle plus the 4S4CVD strut's 10 kg; VEHICLE.md)";
        /// Roll moment of inertia `I_a` about the axle's centre.
        roll_inertia_kg_m2: f64 = 70.0, "kg m2", Bound::Within(1e-3, 1e6),
            "roll moment of inertia of the axle with its wheels about its centre",
            "assumption: two 45 kg wheels at 0.74 m (49 kg m2) and a 100 kg tube of 1.4 m (16 kg m2)";
        /// Track `T`: lateral distance between the tyres' contact centres.
        track_m: f64 = 1.486, "m", Bound::Within(1e-2, 10.0),
            "lateral distance between the left and right tyres' contact centres",
            "assumption: 1486 mm, Land Rover's published track of the Defender 110 (not in VEHICLE.md's sources)";
        /// Strut spacing `s`: lateral distance between the left and right struts.
        strut_spacing_m: f64 = 1.05, "m", Bound::Within(1e-2, 10.0),
            "lateral distance between the left and right struts (the coil seats they replace)",
            "assumption: the coil seats of a Defender axle sit about 0.2 m inboard of each wheel";
        /// Height `h_rc` of the roll centre: where the lateral links (Panhard rod, A-frame)
        /// pass the axle's side force to the body.
        roll_centre_height_m: f64 = 0.45, "m", Bound::Within(0.0, 10.0),
            "height above the ground at which the lateral links pass the axle's side force to the body (the roll centre)",
            "assumption: a Panhard rod (front) or A-frame apex (rear) of a Defender about 0.05 m above the axle's centre";
        /// Height of the axle's centre (the wheels' loaded radius).
        wheel_centre_height_m: f64 = 0.39, "m", Bound::Within(1e-3, 10.0),
            "height of the axle's centre above the ground (the tyres' loaded radius)",
            "235/85R16: 0.403 m unloaded less the static deflection";
        /// Lateral stiffness `k_L` of the links between axle and body.
        lateral_link_stiffness_n_m: f64 = 5e6, "N/m", Bound::Within(1e3, 1e9),
            "lateral stiffness of the links (rod and bushes) between the axle and the body at the roll centre",
            "assumption: rubber-bushed Panhard rod, 5 kN/mm";
        /// Lateral damping `c_L` of the links.
        lateral_link_damping_n_s_m: f64 = 1e4, "N s/m", Bound::Within(0.0, 1e7),
            "lateral damping of the links' bushes",
            "assumption: about a fifth of critical for the axle's 190 kg on 5 kN/mm";
        /// Roll stiffness `K_arb` of an anti-roll bar between axle and body; 0 for none.
        anti_roll_n_m_rad: f64 = 0.0, "N m/rad", Bound::Within(0.0, 1e8),
            "roll stiffness of an anti-roll bar between the axle and the body (0: none)",
            "the 4S4 carries the vehicle's roll stiffness in its struts; a bar is an option";
    }
}

hydrostrut::parameters! {
    /// The steering: the road wheels' angle from the steering wheel's.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct SteeringParams, keys SteeringKeys {
        /// Overall ratio `i_s`: steering-wheel angle per road-wheel angle.
        ratio: f64 = 17.0, "-", Bound::Within(0.1, 1000.0),
            "steering-wheel angle per road-wheel angle (the overall steering ratio)",
            "assumption: the Defender's recirculating-ball box with its linkage, about 17:1";
        /// First-order lag `tau_s` of the road-wheel angle behind the commanded one.
        lag_s: f64 = 0.0, "s", Bound::Within(0.0, 10.0),
            "time constant of the steering system's first-order lag (0: none)",
            "assumption: none by default; 0.05-0.1 s is typical of a compliant system";
    }
}

hydrostrut::parameters! {
    /// The 4S4 switch's vehicle signals: each reaches the switch's `handling_on` level (its
    /// lateral acceleration, m/s2) at the value given here; the switch reads the largest
    /// (`controller.handling_on` and `handling_off` keep their hysteresis). 0 leaves a signal out.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct SwitchParams, keys SwitchKeys {
        /// Body roll angle that counts as `handling_on`.
        roll_angle_on_rad: f64 = 0.035, "rad", Bound::Within(0.0, 1.0),
            "body roll angle at which the switch goes to handling mode (0: not read)",
            "roll angle is a suitable handling metric and switching criterion (Uys, Els & Thoresson, J. Terramechanics; VEHICLE.md); 2 deg an assumption";
        /// Body roll rate that counts as `handling_on`.
        roll_rate_on_rad_s: f64 = 0.0, "rad/s", Bound::Within(0.0, 100.0),
            "body roll rate at which the switch goes to handling mode (0: not read)",
            "not read by default";
        /// Steering-wheel rate that counts as `handling_on`.
        steer_rate_on_rad_s: f64 = 0.0, "rad/s", Bound::Within(0.0, 1000.0),
            "steering-wheel rate at which the switch goes to handling mode (0: not read)",
            "not read by default; 100 deg/s (1.75 rad/s) anticipates a lane change";
    }
}

hydrostrut::parameters! {
    /// The drive and brakes, and the driver's speed loop, of a driven run.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct DriveParams, keys DriveKeys {
        /// Share `s_f` of the drive force at the front wheels.
        front_drive_share: f64 = 0.5, "-", Bound::Within(0.0, 1.0),
            "share of the drive force at the front wheels (the rest at the rear)",
            "the Defender 110's permanent four-wheel drive: the LT230 transfer box's centre differential splits the torque 50:50";
        /// Share of the brake force at the front wheels.
        front_brake_share: f64 = 0.6, "-", Bound::Within(0.0, 1.0),
            "share of the brake force at the front wheels (the rest at the rear)",
            "assumption: a front bias of 60 %, typical of a light truck with a nearly even static load";
        /// Time constant `tau_u` of the driver's speed loop.
        speed_time_constant_s: f64 = 1.0, "s", Bound::Within(1e-3, 100.0),
            "time constant with which the driver takes out a speed error",
            "assumption: a driver holding a speed within a second";
        /// Largest acceleration `a_drive` the driver asks of the drive.
        max_drive_m_s2: f64 = 3.0, "m/s2", Bound::Within(0.0, 50.0),
            "the largest forward acceleration the driver asks for (the drive train's limit)",
            "assumption: a Defender 110's low-gear tractive limit is about 0.3 g";
        /// Largest deceleration `a_brake` the driver asks of the brakes.
        max_brake_m_s2: f64 = 9.0, "m/s2", Bound::Within(0.0, 100.0),
            "the largest deceleration the driver asks for (the tyres limit what is delivered)",
            "assumption: a full brake application asks for more than the tyres' 0.85 g";
    }
}

/// The two axles' defaults.
pub fn default_axles() -> [AxleParams; 2] {
    [AxleParams::default(); 2]
}
