//! Discrete road events on a flat road, each starting at a distance with a height and a length:
//!
//! ```text
//! bump    z = h sin(pi u)                         u = (s - s0) / L in [0, 1]
//! pothole z = -h, entered and left over ramps of r = min(L/4, 0.05 m): -h (1 - cos(pi u_r)) / 2
//! step    z = h (1 - cos(pi u)) / 2 over the length, h beyond it
//! ```
//!
//! Every shape has a continuous height (the step and the pothole's edges are raised-cosine
//! ramps), so the road's rate `V dz/ds` stays finite; a tyre envelopes sharper edges
//! ([`super::Enveloped`]).

use super::{Profile, RoadError};
use std::f64::consts::PI;

/// The shape of an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// A half-sine bump of height `h` over its length.
    Bump,
    /// A depression of depth `h` over its length with short raised-cosine edges.
    Pothole,
    /// A rise of `h` over its length (negative: a drop), staying at `h` after it.
    Step,
}

impl EventKind {
    /// The kind named `name` (`bump`, `pothole`, `step`).
    pub fn parse(name: &str) -> Result<Self, RoadError> {
        match name {
            "bump" => Ok(EventKind::Bump),
            "pothole" => Ok(EventKind::Pothole),
            "step" => Ok(EventKind::Step),
            other => Err(RoadError::Malformed {
                what: format!("event kind `{other}`"),
                reason: "is not bump, pothole or step".into(),
            }),
        }
    }
}

/// One event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event {
    /// Its shape.
    pub kind: EventKind,
    /// Distance where it starts, m.
    pub start_m: f64,
    /// Height (bump, step) or depth (pothole), m.
    pub height_m: f64,
    /// Length, m.
    pub length_m: f64,
}

impl Event {
    fn at(&self, s: f64) -> (f64, f64) {
        let (h, l) = (self.height_m, self.length_m);
        let u = (s - self.start_m) / l;
        match self.kind {
            EventKind::Bump if (0.0..=1.0).contains(&u) => {
                (h * (PI * u).sin(), h * PI / l * (PI * u).cos())
            }
            EventKind::Step if u >= 1.0 => (h, 0.0),
            EventKind::Step if u > 0.0 => (
                0.5 * h * (1.0 - (PI * u).cos()),
                0.5 * h * PI / l * (PI * u).sin(),
            ),
            EventKind::Pothole if (0.0..=1.0).contains(&u) => {
                let r = (0.25 * l).min(0.05);
                let x = s - self.start_m;
                let ramp = |y: f64| {
                    (
                        -0.5 * h * (1.0 - (PI * y / r).cos()),
                        -0.5 * h * PI / r * (PI * y / r).sin(),
                    )
                };
                if x < r {
                    ramp(x)
                } else if x > l - r {
                    let (z, d) = ramp(l - x);
                    (z, -d)
                } else {
                    (-h, 0.0)
                }
            }
            _ => (0.0, 0.0),
        }
    }
}

/// Events on a flat road.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Events(Vec<Event>);

impl Events {
    /// The events, each checked: start 0 to 1e7 m, height -2 to 2 m, length 1 mm to 10 km.
    pub fn new(events: Vec<Event>) -> Result<Self, RoadError> {
        for (k, e) in events.iter().enumerate() {
            let n = |what: &str| format!("event {} {what}", k + 1);
            // bounds of a road's features, so that no event makes a height or slope overflow
            for (what, v, lo, hi) in [
                ("start_m", e.start_m, 0.0, 1e7),
                ("height_m", e.height_m, -2.0, 2.0),
                ("length_m", e.length_m, 1e-3, 1e4),
            ] {
                if !(v.is_finite() && v >= lo && v <= hi) {
                    return Err(RoadError::Invalid {
                        name: n(what),
                        value: v,
                        reason: format!("must be from {lo} to {hi} m"),
                    });
                }
            }
        }
        Ok(Self(events))
    }

    /// The events.
    pub fn events(&self) -> &[Event] {
        &self.0
    }
}

impl Profile for Events {
    fn at(&self, s_m: f64) -> (f64, f64) {
        self.0.iter().fold((0.0, 0.0), |(z, d), e| {
            let (a, b) = e.at(s_m);
            (z + a, d + b)
        })
    }
    fn length_m(&self) -> f64 {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slopes_are_the_derivatives_of_the_heights_and_shapes_are_right() {
        let ev = Events::new(vec![
            Event {
                kind: EventKind::Bump,
                start_m: 1.0,
                height_m: 0.05,
                length_m: 0.5,
            },
            Event {
                kind: EventKind::Pothole,
                start_m: 3.0,
                height_m: 0.08,
                length_m: 0.6,
            },
            Event {
                kind: EventKind::Step,
                start_m: 5.0,
                height_m: -0.1,
                length_m: 0.2,
            },
        ])
        .unwrap();
        let e = 1e-7;
        for k in 0..8000 {
            let s = k as f64 * 1e-3 + 0.0005;
            let fd = (ev.at(s + e).0 - ev.at(s - e).0) / (2.0 * e);
            assert!(
                (fd - ev.at(s).1).abs() < 1e-5,
                "s = {s}: {fd} vs {}",
                ev.at(s).1
            );
        }
        assert!((ev.at(1.25).0 - 0.05).abs() < 1e-12);
        assert!((ev.at(3.3).0 + 0.08).abs() < 1e-12);
        assert!((ev.at(7.0).0 + 0.1).abs() < 1e-12);
        assert_eq!(ev.at(0.5).0, 0.0);
    }

    #[test]
    fn bad_events_are_named() {
        let e = Events::new(vec![Event {
            kind: EventKind::Bump,
            start_m: 0.0,
            height_m: 0.1,
            length_m: 0.0,
        }])
        .unwrap_err()
        .to_string();
        assert!(e.contains("event 1 length_m"), "{e}");
        assert!(EventKind::parse("hump")
            .unwrap_err()
            .to_string()
            .contains("hump"));
    }
}
