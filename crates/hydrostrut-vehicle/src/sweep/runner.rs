//! The runs of a sweep: run `i` is design point `d` on road `r` at speed `s` with seed `e`
//! under controller `c` (the design slowest, the controller fastest), computed from its index
//! alone, so that any worker, thread or shard runs any subset and gets the same row. A run that
//! fails (bottoming, cavitation, a configuration out of range) gives a row with its reason.

use super::columns::metric_names;
pub use super::columns::metric_values;
use super::design::{design, Design};
use super::spec::{ModelKind, SweepSpec};
use super::vehicle::{manoeuvres, scale_accumulators, FullRun, SweepVehicle};
use crate::control::ControllerKind;
use crate::full::manoeuvre::steer::ManoeuvreSpec;
use crate::road::spec::{parse_event, split_track_events, Base};
use crate::scenario::{Course, Scenario, Setup};
use hydrostrut::config::{StrutConfig, StrutData};
use hydrostrut::valve::ValveParams;

/// The derived factor: the total charge volume of the accumulators, m3.
pub const TOTAL_VOLUME: &str = "accumulators.total_volume_m3";
/// The derived factor: accumulator 1's share of the total charge volume.
pub const SPLIT_1: &str = "accumulators.split_1";

/// One run's result: the metrics kept (NaN for a failed run) and its status.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRow {
    /// Run index.
    pub run: usize,
    /// Design point.
    pub design: usize,
    /// The factors' values.
    pub factors: Vec<f64>,
    /// Road (`iso:C`).
    pub road: String,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Road seed.
    pub seed: u64,
    /// The manoeuvre (the full vehicle's runs; `None` for the quarter car's).
    pub manoeuvre: Option<String>,
    /// Controller.
    pub controller: String,
    /// `None` when the run succeeded, else why it failed.
    pub error: Option<String>,
    /// Levelled charge pressures of accumulators 1 and 2, Pa (NaN when absent or failed; the
    /// full vehicle's front left strut).
    pub charge_pressure_pa: [f64; 2],
    /// The metrics kept, in the order of [`Sweep::metric_names`].
    pub metrics: Vec<f64>,
}

/// The most runs of a sweep.
pub const MAX_RUNS: usize = 100_000_000;

/// The longest run of a sweep, s.
pub const MAX_DURATION_S: f64 = 1e5;

/// A sweep ready to run: the spec, its design, the base configurations and the strut's data.
#[derive(Debug, Clone)]
pub struct Sweep {
    spec: SweepSpec,
    bases: Vec<Base>,
    events: Vec<crate::road::Event>,
    track_events: [Vec<crate::road::Event>; 2],
    design: Design,
    runs: usize,
    vehicle: SweepVehicle,
    strut: StrutConfig,
    data: StrutData,
    metrics: Vec<String>,
    manoeuvres: Vec<String>,
    controllers: Vec<String>,
    instance: u64,
}

static INSTANCES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

thread_local! {
    /// The last levelled corner of this thread, by sweep instance and design: the runs of one
    /// design (every road, speed, seed and controller) follow each other, and levelling builds a
    /// strut per iteration.
    static LEVELLED: std::cell::RefCell<Option<(u64, usize, crate::level::Leveled)>> =
        const { std::cell::RefCell::new(None) };
}

impl Sweep {
    /// The sweep of `spec` on the base configurations and the strut's data files (read by the
    /// front end); every name in the spec is checked here.
    pub fn new(
        spec: SweepSpec,
        vehicle: impl Into<SweepVehicle>,
        strut: StrutConfig,
        data: StrutData,
    ) -> Result<Self, String> {
        let bases = spec
            .run
            .roads
            .iter()
            .map(|r| {
                if r.starts_with("profile:") {
                    Err(format!("road {r}: a recorded profile is read by the loader (`sweep::load`), relative to the spec"))
                } else {
                    Base::parse(r).map_err(|e| e.to_string())
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        Self::with_roads(spec, bases, vehicle, strut, data)
    }

    /// As [`Sweep::new`], with the roads of `spec.run.roads` given as bases (in their order), as
    /// the loader reads recorded profiles (`profile:FILE`).
    pub fn with_roads(
        spec: SweepSpec,
        bases: Vec<Base>,
        vehicle: impl Into<SweepVehicle>,
        strut: StrutConfig,
        data: StrutData,
    ) -> Result<Self, String> {
        let vehicle: SweepVehicle = vehicle.into();
        let model = vehicle.model();
        if spec.model != model {
            return Err(format!(
                "the spec's model is {:?} but the vehicle given is the {:?} model's",
                spec.model, model
            ));
        }
        if bases.len() != spec.run.roads.len() {
            return Err(format!(
                "{} roads given for the {} of the spec",
                bases.len(),
                spec.run.roads.len()
            ));
        }
        let design = design(&spec.design, &spec.factors)?;
        // factors: names the tables know, not ones that change how the data are built
        for f in &spec.factors {
            let name = f.name.as_str();
            if name == TOTAL_VOLUME || name == SPLIT_1 {
                continue;
            }
            let (section, key) = name
                .split_once('.')
                .ok_or_else(|| format!("factor {name}: expected section.key"))?;
            let known = if vehicle.is_vehicle_section(section) {
                vehicle.get_f64(section, key).is_some()
            } else {
                strut.get_f64(section, key).is_some()
            };
            if !known {
                return Err(format!("factor {name}: no numeric parameter of that name in the vehicle's or the strut's table"));
            }
            let k = ValveParams::KEYS;
            if section.starts_with("valve")
                && (key == k.map_transform_scale_pa || key == k.max_current_a)
            {
                return Err(format!("factor {name}: it changes how the valve map is built, which a sweep does not redo per run"));
            }
        }
        let r = &spec.run;
        let manoeuvres = manoeuvres(model, &r.manoeuvres)?;
        let names: Vec<&str> = manoeuvres.iter().map(String::as_str).collect();
        let known = metric_names(model, &names);
        let metrics = if spec.metrics.is_empty() {
            known.clone()
        } else {
            spec.metrics.clone()
        };
        if let Some(m) = metrics.iter().find(|m| !known.contains(m)) {
            return Err(format!("metric {m}: not one of {}", known.join(", ")));
        }
        if r.roads.is_empty() || r.speeds_kmh.is_empty() || r.seeds.is_empty() {
            return Err("run: roads, speeds_kmh and seeds need one value at least".into());
        }
        // what is wrong for every run is refused here, before any run
        vehicle
            .validate()
            .map_err(|e| format!("the vehicle: {e}"))?;
        strut.validate().map_err(|e| format!("the strut: {e}"))?;
        let dt = vehicle.dt_s();
        if !(r.duration_s.is_finite() && r.duration_s >= dt && r.duration_s <= MAX_DURATION_S) {
            return Err(format!(
                "run.duration_s = {:?}: must be from one time step ({dt} s) to {MAX_DURATION_S} s",
                r.duration_s
            ));
        }
        for &v in &r.speeds_kmh {
            if !(v.is_finite() && v > 0.0 && v <= 1000.0) {
                return Err(format!(
                    "run.speeds_kmh: {v} km/h, must be above 0 and at most 1000"
                ));
            }
            // the longest road a run tabulates (ISO roads on a grid of speed x dt, at most 2 cm)
            let driven = v / 3.6 * r.duration_s;
            let samples = driven / (v / 3.6 * dt).min(0.02);
            if samples > crate::road::MAX_SAMPLES {
                return Err(format!(
                    "run: {} s at {v} km/h drives {driven:.0} m, {samples:e} road samples, at most {:e}: shorten the runs",
                    r.duration_s,
                    crate::road::MAX_SAMPLES
                ));
            }
            if let SweepVehicle::Full(f) = &vehicle {
                for m in &manoeuvres {
                    let spec = ManoeuvreSpec {
                        name: m.clone(),
                        ..Default::default()
                    };
                    spec.build(f.body.width_m, v / 3.6)
                        .map_err(|e| format!("run.manoeuvres: {m} at {v} km/h: {e}"))?;
                }
            }
        }
        let (events, track_events) = match model {
            ModelKind::Quarter => (
                r.events
                    .iter()
                    .map(|e| parse_event(e))
                    .collect::<Result<Vec<_>, _>>()
                    .map_err(|e| e.to_string())?,
                Default::default(),
            ),
            ModelKind::Full => split_track_events(&r.events).map_err(|e| e.to_string())?,
        };
        for list in std::iter::once(&events).chain(&track_events) {
            crate::road::Events::new(list.clone()).map_err(|e| format!("run.events: {e}"))?;
        }
        let controllers = if r.controllers.is_empty() {
            vec![vehicle.controller().name().to_string()]
        } else {
            r.controllers.clone()
        };
        for c in &controllers {
            ControllerKind::from_name(c)?;
        }
        let runs = [
            design.len(),
            r.roads.len(),
            r.speeds_kmh.len(),
            r.seeds.len(),
            manoeuvres.len(),
            controllers.len(),
        ]
        .into_iter()
        .try_fold(1usize, |t, n| t.checked_mul(n).filter(|&t| t <= MAX_RUNS))
        .ok_or_else(|| {
            format!(
                "the sweep has more than {MAX_RUNS} runs ({} designs x {} roads x {} speeds x {} seeds x {} manoeuvres x {} controllers)",
                design.len(),
                r.roads.len(),
                r.speeds_kmh.len(),
                r.seeds.len(),
                manoeuvres.len(),
                controllers.len()
            )
        })?;
        Ok(Self {
            spec,
            bases,
            events,
            track_events,
            design,
            runs,
            vehicle,
            strut,
            data,
            metrics,
            manoeuvres,
            controllers,
            instance: INSTANCES.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        })
    }

    /// Number of runs.
    pub fn len(&self) -> usize {
        self.runs
    }

    /// Whether the sweep has no runs.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Steps of one run.
    pub fn steps_per_run(&self) -> usize {
        (self.spec.run.duration_s / self.vehicle.dt_s()).round() as usize
    }

    /// The spec.
    pub fn spec(&self) -> &SweepSpec {
        &self.spec
    }

    /// Names of the factors, in row order.
    pub fn factor_names(&self) -> Vec<String> {
        self.spec.factors.iter().map(|f| f.name.clone()).collect()
    }

    /// Every column of a row, in order: run, design, the factors, road, speed_kmh, seed, the
    /// manoeuvre (the full vehicle's sweeps only), controller, status (`ok` or `failed`),
    /// error, the levelled charge pressures, the metrics.
    pub fn columns(&self) -> Vec<String> {
        let mut c: Vec<String> = vec!["run".into(), "design".into()];
        c.extend(self.factor_names());
        c.extend(["road", "speed_kmh", "seed"].map(String::from));
        if self.vehicle.model() == ModelKind::Full {
            c.push("manoeuvre".into());
        }
        c.extend(
            [
                "controller",
                "status",
                "error",
                "charge_pressure_1_pa",
                "charge_pressure_2_pa",
            ]
            .map(String::from),
        );
        c.extend(self.metrics.iter().cloned());
        c
    }

    /// Names of the metrics kept, in row order.
    pub fn metric_names(&self) -> &[String] {
        &self.metrics
    }

    /// Runs run `i` (panics if `i >= len()`: [`Sweep::try_run`] does not).
    pub fn run(&self, i: usize) -> SweepRow {
        let r = &self.spec.run;
        let mut k = i;
        let c = k % self.controllers.len();
        k /= self.controllers.len();
        let m = k % self.manoeuvres.len();
        k /= self.manoeuvres.len();
        let e = k % r.seeds.len();
        k /= r.seeds.len();
        let s = k % r.speeds_kmh.len();
        k /= r.speeds_kmh.len();
        let rd = k % r.roads.len();
        let d = k / r.roads.len();
        let mut row = SweepRow {
            run: i,
            design: d,
            factors: self.design.point(d),
            road: r.roads[rd].clone(),
            speed_kmh: r.speeds_kmh[s],
            seed: r.seeds[e],
            manoeuvre: (self.vehicle.model() == ModelKind::Full)
                .then(|| self.manoeuvres[m].clone()),
            controller: self.controllers[c].clone(),
            error: None,
            charge_pressure_pa: [f64::NAN; 2],
            metrics: vec![f64::NAN; self.metrics.len()],
        };
        if let Err(e) = self.fill(&mut row, rd) {
            row.error = Some(e);
        }
        row
    }

    /// Runs run `i`, or says that the sweep has no such run.
    pub fn try_run(&self, i: usize) -> Result<SweepRow, String> {
        if i < self.runs {
            Ok(self.run(i))
        } else {
            Err(format!(
                "run {i}: the sweep has runs 0 to {}",
                self.runs - 1
            ))
        }
    }

    /// The vehicle and the strut of design point `factors`.
    fn configured(&self, factors: &[f64]) -> Result<(SweepVehicle, StrutConfig), String> {
        let (mut vehicle, mut strut) = (self.vehicle.clone(), self.strut.clone());
        let (mut total, mut split) = (None, None);
        for (f, &x) in self.spec.factors.iter().zip(factors) {
            match f.name.as_str() {
                TOTAL_VOLUME => total = Some(x),
                SPLIT_1 => split = Some(x),
                name => {
                    let (section, key) = crate::scenario::split(name).map_err(|e| e.to_string())?;
                    let theirs = vehicle.is_vehicle_section(section);
                    let r = match &mut vehicle {
                        _ if !theirs => {
                            crate::scenario::set_strut(&mut strut, name, &x.to_string())
                        }
                        SweepVehicle::Quarter(v) => v.set_f64(section, key, x).map_err(Into::into),
                        SweepVehicle::Full(v) => v.set_f64(section, key, x).map_err(Into::into),
                    };
                    r.map_err(|e| e.to_string())?;
                }
            }
        }
        if total.is_some() || split.is_some() {
            scale_accumulators(&mut strut, total, split)?;
        }
        Ok((vehicle, strut))
    }

    /// Runs `row` on road `rd` of the spec.
    fn fill(&self, row: &mut SweepRow, rd: usize) -> Result<(), String> {
        let (vehicle, strut) = self.configured(&row.factors)?;
        let kind = ControllerKind::from_name(&row.controller).map_err(|e| e.to_string())?;
        let base = match &self.bases[rd] {
            Base::Iso { class, .. } => Base::Iso {
                class: *class,
                seed: row.seed,
            },
            other => other.clone(),
        };
        let course = Course {
            base,
            events: self.events.clone(),
            speed_m_s: row.speed_kmh / 3.6,
            duration_s: self.spec.run.duration_s,
        };
        let all = match vehicle {
            SweepVehicle::Quarter(mut v) => {
                v.controller.kind = kind;
                self.quarter(Setup { vehicle: *v, strut }, course, row)?
            }
            SweepVehicle::Full(mut v) => {
                v.controller.kind = kind;
                let (summary, charge) = FullRun {
                    vehicle: *v,
                    strut,
                    data: &self.data,
                    course,
                    track_events: self.track_events.clone(),
                    manoeuvre: row.manoeuvre.as_deref().unwrap_or("none"),
                }
                .run()?;
                row.charge_pressure_pa = charge;
                super::columns::values(&serde_json::to_value(&summary).unwrap_or_default())
            }
        };
        for (k, name) in self.metrics.iter().enumerate() {
            row.metrics[k] = all
                .iter()
                .find(|(n, _)| n == name)
                .map_or(f64::NAN, |x| x.1);
        }
        Ok(())
    }

    /// The quarter car's run of `setup` on `course` (its corner levelled once per design and
    /// thread), with its levelled charge pressures in `row`: its metrics by name.
    fn quarter(
        &self,
        setup: Setup,
        course: Course,
        row: &mut SweepRow,
    ) -> Result<Vec<(String, f64)>, String> {
        setup.validate().map_err(|e| e.to_string())?;
        let key = (self.instance, row.design);
        let cached = LEVELLED.with(|c| {
            c.borrow()
                .as_ref()
                .filter(|(i, d, _)| (*i, *d) == key)
                .map(|(_, _, l)| l.clone())
        });
        let l = match cached {
            Some(l) => l,
            None => {
                let params = setup
                    .strut
                    .strut_params(&self.data)
                    .map_err(|e| e.to_string())?;
                let l = setup.level(&params).map_err(|e| e.to_string())?;
                LEVELLED.with(|c| *c.borrow_mut() = Some((key.0, key.1, l.clone())));
                l
            }
        };
        for (k, p) in l.report.charge_pressure_pa.iter().enumerate().take(2) {
            row.charge_pressure_pa[k] = *p;
        }
        let scenario = Scenario {
            setup,
            course,
            handling: None,
        };
        let summary = scenario
            .build_on(l)
            .and_then(|b| b.run(|_| true))
            .map_err(|e| e.to_string())?;
        Ok(metric_values(&summary.metrics))
    }
}
