//! A road described in a few words, as the command line and Python take it, and the road it
//! builds for a run:
//!
//! - `iso:C` (ISO 8608 class A-H), optionally `iso:C:SEED`; `flat`; or a recorded profile given
//!   as data;
//! - events `bump:START,HEIGHT,LENGTH`, `pothole:...`, `step:...` (metres) on top;
//! - the tyre's contact length for enveloping (0: point contact).

use super::{
    Drive, Event, EventKind, Events, Profile, RandomRoad, RecordedRoad, RoadError, Sum, Tabulated,
};

/// The base profile of a road.
#[derive(Debug, Clone, PartialEq)]
pub enum Base {
    /// No roughness.
    Flat,
    /// An ISO 8608 random road.
    Iso {
        /// Class, A to H.
        class: char,
        /// Seed of the phases.
        seed: u64,
    },
    /// A recorded profile: distances and elevations, m, and the data's name.
    Recorded(Vec<f64>, Vec<f64>, String),
}

impl Base {
    /// `flat`, `iso:C` or `iso:C:SEED` (a recorded profile is data: [`Base::Recorded`]).
    pub fn parse(text: &str) -> Result<Self, RoadError> {
        let bad = |reason: &str| RoadError::Malformed {
            what: format!("`{text}`"),
            reason: reason.into(),
        };
        let parts: Vec<&str> = text.split(':').collect();
        match parts.as_slice() {
            ["flat"] => Ok(Base::Flat),
            ["iso", class] | ["iso", class, _] => {
                let c = class
                    .chars()
                    .next()
                    .filter(|c| class.len() == 1 && "ABCDEFGH".contains(c.to_ascii_uppercase()))
                    .ok_or_else(|| bad("needs an ISO 8608 class A to H, as in iso:C"))?;
                let seed = match parts.get(2) {
                    Some(s) => s
                        .parse()
                        .map_err(|_| bad("the seed must be a whole number, as in iso:C:7"))?,
                    None => 1,
                };
                Ok(Base::Iso {
                    class: c.to_ascii_uppercase(),
                    seed,
                })
            }
            _ => Err(bad("is not flat, iso:CLASS or iso:CLASS:SEED")),
        }
    }
}

/// An event from `KIND:START,HEIGHT,LENGTH` (metres).
pub fn parse_event(text: &str) -> Result<Event, RoadError> {
    let bad = || RoadError::Malformed {
        what: format!("event `{text}`"),
        reason: "is not KIND:START,HEIGHT,LENGTH with KIND bump, pothole or step (metres), as in \
                 bump:10,0.05,0.5"
            .into(),
    };
    let (kind, rest) = text.split_once(':').ok_or_else(bad)?;
    let kind = EventKind::parse(kind)?;
    let v: Vec<f64> = rest
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    match v.as_slice() {
        [start_m, height_m, length_m] => Ok(Event {
            kind,
            start_m: *start_m,
            height_m: *height_m,
            length_m: *length_m,
        }),
        _ => Err(bad()),
    }
}

/// An event of the full vehicle's two tracks: `[left:|right:]KIND:START,HEIGHT,LENGTH`; without
/// a side it lies across both (`None`), with one under that side's wheels only (`Some(0)`
/// left, `Some(1)` right).
pub fn parse_track_event(text: &str) -> Result<(Option<usize>, Event), RoadError> {
    let (side, rest) = match text.split_once(':') {
        Some(("left", rest)) => (Some(0), rest),
        Some(("right", rest)) => (Some(1), rest),
        _ => (None, text),
    };
    Ok((side, parse_event(rest)?))
}

/// The events of `texts` ([`parse_track_event`]): those across both tracks, and those under
/// the left and the right wheels only.
pub fn split_track_events(texts: &[String]) -> Result<(Vec<Event>, [Vec<Event>; 2]), RoadError> {
    let (mut both, mut sides) = (Vec::new(), [Vec::new(), Vec::new()]);
    for t in texts {
        match parse_track_event(t)? {
            (None, e) => both.push(e),
            (Some(i), e) => sides[i].push(e),
        }
    }
    Ok((both, sides))
}

/// The road for a run of `duration_s` at `speed_m_s` with steps of `dt_s`: the base, the
/// events on it, enveloped over `contact_length_m` (when positive). ISO roads are generated on
/// a grid of `min(speed dt, 2 cm)` with harmonics up to 2.83 cycles/m (the classification
/// range of ISO 8608), waviness 2.
pub fn build(
    base: &Base,
    events: &[Event],
    speed_m_s: f64,
    duration_s: f64,
    dt_s: f64,
    contact_length_m: f64,
) -> Result<Drive, RoadError> {
    let c = Course::new(speed_m_s, duration_s, dt_s, contact_length_m)?;
    c.finish(c.base(base)?, events)
}

/// The left and right tracks, `track_m` apart, for a run as [`build`] makes one: an ISO road's
/// tracks are coherent as an isotropic surface's ([`super::coherence`]; the left track is the
/// road [`build`] makes), a flat road or a recorded profile lies under both, `events` lie
/// across both and `per_track` under one side each (left, right).
#[allow(clippy::too_many_arguments)]
pub fn build_tracks(
    base: &Base,
    events: &[Event],
    per_track: &[Vec<Event>; 2],
    speed_m_s: f64,
    duration_s: f64,
    dt_s: f64,
    contact_length_m: f64,
    track_m: f64,
) -> Result<[Drive; 2], RoadError> {
    let c = Course::new(speed_m_s, duration_s, dt_s, contact_length_m)?;
    let (left, right): (Box<dyn Profile>, Box<dyn Profile>) = match base {
        Base::Iso { class, seed } => {
            super::positive("track_m", track_m)?;
            let (l, r) = RandomRoad::iso_tracks(*class, 2.0, c.length, c.dx, 2.83, *seed, track_m)?;
            (Box::new(l), Box::new(r))
        }
        other => (c.base(other)?, c.base(other)?),
    };
    let on = |i: usize| -> Vec<Event> { events.iter().chain(&per_track[i]).copied().collect() };
    Ok([c.finish(left, &on(0))?, c.finish(right, &on(1))?])
}

/// What every track of a run shares: its speed, length and grid.
struct Course {
    speed_m_s: f64,
    duration_s: f64,
    contact_length_m: f64,
    length: f64,
    dx: f64,
}

impl Course {
    fn new(
        speed_m_s: f64,
        duration_s: f64,
        dt_s: f64,
        contact_length_m: f64,
    ) -> Result<Self, RoadError> {
        // before a road is generated for it
        super::check_speed(speed_m_s)?;
        super::positive("duration_s", duration_s)?;
        Ok(Self {
            speed_m_s,
            duration_s,
            contact_length_m,
            length: speed_m_s * duration_s + contact_length_m + 1.0,
            dx: (speed_m_s * dt_s).min(0.02),
        })
    }

    /// The base as one track.
    fn base(&self, base: &Base) -> Result<Box<dyn Profile>, RoadError> {
        let (speed_m_s, duration_s) = (self.speed_m_s, self.duration_s);
        match base {
            Base::Flat => Ok(Box::new(Sum(Vec::new()))),
            Base::Iso { class, seed } => Ok(Box::new(RandomRoad::iso(
                *class,
                2.0,
                self.length,
                self.dx,
                2.83,
                *seed,
            )?)),
            Base::Recorded(s, z, source) => {
                let r = RecordedRoad::new(s, z, source)?;
                if r.length_m() < speed_m_s * duration_s + 0.5 * self.contact_length_m {
                    return Err(RoadError::Invalid {
                        name: format!("{source}: the profile's length"),
                        value: r.length_m(),
                        reason: format!(
                            "m is shorter than the {} m the run drives ({duration_s} s at {speed_m_s} m/s)",
                            speed_m_s * duration_s
                        ),
                    });
                }
                Ok(Box::new(r))
            }
        }
    }

    /// `base` with the events on it, enveloped, driven.
    fn finish(&self, base: Box<dyn Profile>, events: &[Event]) -> Result<Drive, RoadError> {
        // without events the base alone: a sum would add their zero at every evaluation
        let mut profile: Box<dyn Profile> = if events.is_empty() {
            base
        } else {
            Box::new(Sum(vec![base, Box::new(Events::new(events.to_vec())?)]))
        };
        let contact_length_m = self.contact_length_m;
        if contact_length_m > 0.0 {
            // the enveloped road tabulated once over the distance driven (see `envelope`)
            super::positive("tyre contact_length_m", contact_length_m)?;
            let driven = self.speed_m_s * self.duration_s + 1.0;
            profile = Box::new(Tabulated::enveloped(
                profile.as_ref(),
                contact_length_m,
                driven,
            )?);
        }
        Drive::new(profile, self.speed_m_s)
    }
}

/// What is doubtful about the events at this speed and step: a shape the tyre passes in fewer
/// than 10 steps (after enveloping) is not resolved in time, and its energy balance suffers.
pub fn warnings(events: &[Event], speed_m_s: f64, dt_s: f64, contact_length_m: f64) -> Vec<String> {
    events
        .iter()
        .enumerate()
        .filter_map(|(k, e)| {
            let feature = match e.kind {
                EventKind::Pothole => (0.25 * e.length_m).min(0.05),
                _ => e.length_m,
            } + contact_length_m;
            let steps = feature / (speed_m_s * dt_s);
            (steps < 10.0).then(|| {
                format!(
                    "event {} ({:?}, {} m): its shortest feature passes in {steps:.1} steps at {speed_m_s} m/s; lengthen it, envelop it (tyre.contact_length_m) or shorten the step",
                    k + 1,
                    e.kind,
                    e.length_m
                )
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_parse_and_bad_ones_say_what_is_expected() {
        assert_eq!(
            Base::parse("iso:c").unwrap(),
            Base::Iso {
                class: 'C',
                seed: 1
            }
        );
        assert_eq!(
            Base::parse("iso:D:9").unwrap(),
            Base::Iso {
                class: 'D',
                seed: 9
            }
        );
        assert_eq!(Base::parse("flat").unwrap(), Base::Flat);
        assert!(Base::parse("iso:Z")
            .unwrap_err()
            .to_string()
            .contains("A to H"));
        assert!(Base::parse("gravel")
            .unwrap_err()
            .to_string()
            .contains("gravel"));
        let e = parse_event("bump:10,0.05,0.5").unwrap();
        assert_eq!(
            (e.kind, e.start_m, e.height_m, e.length_m),
            (EventKind::Bump, 10.0, 0.05, 0.5)
        );
        assert!(parse_event("bump:10,0.05")
            .unwrap_err()
            .to_string()
            .contains("KIND:START"));
        let d = build(&Base::Flat, &[e], 10.0, 2.0, 1e-3, 0.0).unwrap();
        assert!((d.at(1.025).0 - 0.05).abs() < 1e-12);
        let short = Base::Recorded(vec![0.0, 5.0], vec![0.0, 0.1], "p.csv".into());
        assert!(build(&short, &[], 10.0, 2.0, 1e-3, 0.0)
            .unwrap_err()
            .to_string()
            .contains("p.csv"));
    }
}
