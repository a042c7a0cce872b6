//! A full-vehicle run as data, built once for every front end: the vehicle's and the strut's
//! configurations, the course ([`crate::scenario::Course`]) on two tracks, levelled and built
//! into a run.
//!
//! The tracks ([`crate::road::spec::build_tracks`]): an ISO 8608 road's left track is the
//! quarter car's road of the same seed, its right track as coherent with it as an isotropic
//! surface's tracks the mean track apart ([`crate::road::coherence`]); a flat road or a
//! recorded profile lies under both; the course's events lie across both tracks, the
//! scenario's `track_events` under one side each.
//! The rear wheels meet what the front wheels met a wheelbase earlier (`t - L / v`; the road
//! is flat behind the start).

use super::config::FullConfig;
use super::level::level_struts;
use super::model::FullVehicle;
use super::run::{run, FullSummary};
use super::FullOutput;
use crate::error::VehicleError;
use crate::full::longitudinal::SpeedPlan;
use crate::full::manoeuvre::measure::{
    LaneChangeAccount, ManoeuvreResult, RampAccount, StepAccount,
};
use crate::full::manoeuvre::{Manoeuvre, Steerer};
use crate::level::LevelReport;
use crate::road::spec::{build_tracks, warnings};
use crate::road::{Drive, Event};
use crate::run::RunOptions;
use crate::scenario::Course;
use hydrostrut::config::StrutConfig;
use hydrostrut::strut::{Strut, StrutParams};

/// A full-vehicle run as data.
#[derive(Debug, Clone)]
pub struct FullScenario {
    /// The vehicle.
    pub vehicle: FullConfig,
    /// The strut at every corner.
    pub strut: StrutConfig,
    /// The road and the drive.
    pub course: Course,
    /// What steers it.
    pub manoeuvre: Manoeuvre,
    /// Events under one side's wheels only, left and right (the course's lie across both).
    pub track_events: [Vec<Event>; 2],
    /// A driven run's target speed (`None`: the course's speed held): the vehicle starts at
    /// the target's first speed and its tyres' longitudinal forces move it
    /// ([`crate::full::longitudinal`]).
    pub speed: Option<SpeedPlan>,
}

/// A full-vehicle run ready to drive.
pub struct FullBuilt {
    /// The levelled vehicle.
    pub car: FullVehicle<Strut>,
    /// Each corner's static state, front left first.
    pub level: [LevelReport; 4],
    /// The left and right tracks against time.
    pub tracks: [Drive; 2],
    /// What the configuration and the road made doubtful.
    pub warnings: Vec<String>,
    /// Duration, settling, metrics window.
    pub options: RunOptions,
    /// What it was built from.
    pub scenario: FullScenario,
}

impl FullScenario {
    /// The run of `vehicle` on `strut` over `course` (and `track_events` under one side each)
    /// steered by the manoeuvre `name` (one of [`MANOEUVRES`]) with its default options, built
    /// for the vehicle's width and the course's speed.
    ///
    /// [`MANOEUVRES`]: crate::full::manoeuvre::steer::MANOEUVRES
    pub fn driving(
        vehicle: FullConfig,
        strut: StrutConfig,
        course: Course,
        track_events: [Vec<Event>; 2],
        name: &str,
    ) -> Result<Self, VehicleError> {
        let manoeuvre = crate::full::manoeuvre::steer::ManoeuvreSpec {
            name: name.to_string(),
            ..Default::default()
        }
        .build(vehicle.body.width_m, course.speed_m_s)?;
        Ok(Self {
            vehicle,
            strut,
            course,
            manoeuvre,
            track_events,
            speed: None,
        })
    }

    /// The target speed of a driven run: the scenario's own, else the one its manoeuvre drives
    /// itself with (the constant-radius ramp); `None` holds the course's speed.
    pub fn speed_plan(&self) -> Option<SpeedPlan> {
        self.speed.clone().or_else(|| {
            self.manoeuvre
                .speed_plan(self.course.speed_m_s, self.course.duration_s)
        })
    }

    /// The run on the strut of `params` at every corner: validated, levelled, its tracks built.
    pub fn build(&self, params: &StrutParams) -> Result<FullBuilt, VehicleError> {
        let v = &self.vehicle;
        v.validate()?;
        self.strut
            .validate()
            .map_err(|e| VehicleError::Other(format!("the strut configuration: {e}")))?;
        let (mut car, level) = level_struts(params, v.data(), v.run.leveling, v.run.dt_s)?;
        let c = &self.course;
        let plan = self.speed_plan();
        car.speed_m_s = match &plan {
            None => c.speed_m_s,
            Some(p) => p.target(0.0).0,
        };
        let (dt, contact) = (v.run.dt_s, v.tyre.contact_length_m);
        let track_m = 0.5 * (v.front_axle.track_m + v.rear_axle.track_m);
        // a driven run's tracks reach as far as its target goes, with a margin, when that is
        // beyond the course (a longer road: another realisation of a random one)
        let course_m = c.speed_m_s * c.duration_s;
        let reach = plan.as_ref().map_or(1.0, |p| {
            let far = p.distance_m(c.duration_s);
            if far <= course_m * (1.0 + 1e-9) {
                1.0
            } else {
                1.25 * far / course_m
            }
        });
        let tracks = build_tracks(
            &c.base,
            &c.events,
            &self.track_events,
            c.speed_m_s,
            c.duration_s * reach,
            dt,
            contact,
            track_m,
        )?;
        let mut warn = car.elements[0].warnings();
        if reach > 1.0 && !matches!(c.base, crate::road::spec::Base::Flat) {
            warn.push(format!(
                "the target speed goes {:.0} m in {} s, beyond the course's {course_m:.0} m at {:.1} km/h: the road is made {reach:.2} times longer (a random road's realisation then differs from the course speed's)",
                reach * course_m / 1.25,
                c.duration_s,
                c.speed_m_s * 3.6
            ));
        }
        warn.extend(warnings(&c.events, c.speed_m_s, dt, contact));
        for side in &self.track_events {
            warn.extend(warnings(side, c.speed_m_s, dt, contact));
        }
        if let Manoeuvre::LaneChange(lc) = &self.manoeuvre {
            let need = lc.length_m() / c.speed_m_s;
            if c.duration_s < need {
                warn.push(format!(
                    "the run of {} s ends before the lane change does ({need:.1} s at {:.1} km/h)",
                    c.duration_s,
                    c.speed_m_s * 3.6
                ));
            }
        }
        Ok(FullBuilt {
            car,
            level,
            tracks,
            warnings: warn,
            options: RunOptions {
                duration_s: c.duration_s,
                settle_s: v.run.settle_s,
                metrics_from_s: v.run.metrics_from_s,
            },
            scenario: self.clone(),
        })
    }
}

impl FullBuilt {
    /// The road under each tyre of a driven run, its front axle `x_m` along the road at speed
    /// `u_m_s` (front left, front right, rear left, rear right).
    pub fn roads_at(&self, x_m: f64, u_m_s: f64) -> [(f64, f64); 4] {
        let l = self.car.data.body.wheelbase_m;
        let behind = |d: &Drive| {
            if x_m >= l {
                d.at_distance(x_m - l, u_m_s)
            } else {
                (0.0, 0.0)
            }
        };
        let [lt, rt] = &self.tracks;
        [
            lt.at_distance(x_m, u_m_s),
            rt.at_distance(x_m, u_m_s),
            behind(lt),
            behind(rt),
        ]
    }

    /// The road under each tyre at `t_s` (front left, front right, rear left, rear right).
    pub fn roads(&self, t_s: f64) -> [(f64, f64); 4] {
        let lag = self.car.data.body.wheelbase_m / self.scenario.course.speed_m_s;
        let behind = |d: &Drive| {
            if t_s >= lag {
                d.at(t_s - lag)
            } else {
                (0.0, 0.0)
            }
        };
        let [l, r] = &self.tracks;
        [l.at(t_s), r.at(t_s), behind(l), behind(r)]
    }

    /// Steps of the run.
    pub fn steps(&self) -> usize {
        (self.options.duration_s / self.car.dt_s).round() as usize
    }

    /// Drives the run; `sink` receives every step (the start first) and returns `false` to
    /// stop. The summary carries what the manoeuvre measured.
    pub fn run(
        &self,
        mut sink: impl FnMut(&FullOutput) -> bool,
    ) -> Result<FullSummary, VehicleError> {
        let v = &self.scenario.vehicle;
        let (dt, u) = (self.car.dt_s, self.scenario.course.speed_m_s);
        let l = v.body.wheelbase_m;
        let g = v.body.gravity_m_s2;
        let m = &self.scenario.manoeuvre;
        let mut steer = Steerer::new(m.clone(), v.steering, v.driver, l, u);
        let plan = self.scenario.speed_plan();
        let driven = plan.is_some();
        steer.speed = plan;
        let steerer = std::cell::RefCell::new(steer);
        let data = self.car.data;
        let b = &v.body;
        let ahead = b.cg_to_front_axle_m + b.front_overhang_m - 0.5 * b.length_m;
        let mut lane = match m {
            Manoeuvre::LaneChange(lc) => {
                Some(LaneChangeAccount::new(*lc, b.length_m, b.width_m, ahead))
            }
            _ => None,
        };
        let mut step = match m {
            Manoeuvre::StepSteer { angle_rad, .. } => {
                Some(StepAccount::new(*angle_rad, self.options.duration_s))
            }
            _ => None,
        };
        let mut ramp = matches!(
            m,
            Manoeuvre::SteerRamp { .. } | Manoeuvre::ConstantRadius { .. }
        )
        .then(RampAccount::default);
        let radius = match m {
            Manoeuvre::ConstantRadius { radius_m, .. } => Some(*radius_m),
            _ => None,
        };
        let mut summary = run(
            &self.car,
            |t, x, u| {
                if driven {
                    self.roads_at(x, u)
                } else {
                    self.roads(t)
                }
            },
            |o| {
                let mut s = steerer.borrow_mut();
                (s.next(o, dt), s.drive_n(&data, o, dt))
            },
            v.controller,
            v.signal(),
            self.options,
            |o| {
                let st = steerer.borrow();
                let wheel = st.steering_wheel_rad();
                if let Some(a) = lane.as_mut() {
                    a.push(o);
                }
                if let Some(a) = step.as_mut() {
                    a.push(o, wheel);
                }
                if let Some(a) = ramp.as_mut() {
                    a.push(o, o.lateral.steer_rad, wheel, g);
                }
                sink(o)
            },
        )?;
        summary.manoeuvre = ManoeuvreResult {
            name: m.name(),
            lane_change: lane.map(|a| a.result()),
            step_steer: step.and_then(|a| a.result()),
            circle: ramp.and_then(|a| a.result(l, u, g, radius)),
        };
        Ok(summary)
    }
}
