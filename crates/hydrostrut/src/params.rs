//! The one parameter table: every parameter's key, unit, default, bounds, meaning and source,
//! declared once beside its struct field by [`parameters!`](crate::parameters).
//!
//! The declaration makes the struct (with its `Default`), the table of its fields
//! ([`Parameters::SPECS`]), a `KEYS` constant naming each field (so that code can name a
//! parameter without spelling it), validation against the bounds with messages that name the
//! parameter as `section.key`, and numeric access by key ([`Parameters::get_f64`],
//! [`Parameters::set_f64`]) for hosts such as the FMU. The configuration printer, the FMU's model
//! description and the Python stubs read the table through [`crate::config::parameters`].

use crate::error::ConfigError;

/// The `[strut]` section. Section names of the configuration file also name its parameters in
/// messages (`section.key`).
pub const STRUT: &str = "strut";
/// The `[oil]` section.
pub const OIL: &str = "oil";
/// The `[flow_split]` section.
pub const FLOW_SPLIT: &str = "flow_split";
/// The `[friction]` section.
pub const FRICTION: &str = "friction";

/// The sections of accumulator `n` and valve `n` (1 to 4; a described circuit's third and
/// fourth branches have accumulator sections only, their valves being elements of the
/// branch: `valve_3` and `valve_4` name no section).
pub fn branch_sections(n: usize) -> (&'static str, &'static str) {
    match n {
        1 => ("accumulator_1", "valve_1"),
        2 => ("accumulator_2", "valve_2"),
        3 => ("accumulator_3", "valve_3"),
        _ => ("accumulator_4", "valve_4"),
    }
}

/// What values a parameter takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A real number.
    Real,
    /// A whole number.
    Integer,
    /// One of the listed names.
    Choice(&'static [&'static str]),
    /// Text (a file name).
    Text,
    /// A column of real numbers (a pack's table), each within the bound.
    Table,
}

/// The range a numeric parameter must lie in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// Any value the kind allows.
    Any,
    /// Finite and `> 0`.
    Positive,
    /// Finite and `>= 0`.
    NonNegative,
    /// `0` (instantaneous), positive, or `inf` (never): a time constant.
    TimeConstant,
    /// Finite and strictly between the two values.
    Between(f64, f64),
    /// Finite and at least the value.
    AtLeast(f64),
    /// Finite and from the first value to the second, both included.
    Within(f64, f64),
    /// Exactly `0` (the feature off), or from the first value to the second, both included.
    ZeroOr(f64, f64),
    /// From the first value to the second, both included, or `inf` (never: a threshold that
    /// is never reached).
    OrNever(f64, f64),
}

impl Bound {
    /// Whether `v` lies within the bound.
    pub fn contains(&self, v: f64) -> bool {
        match *self {
            Bound::Any => !v.is_nan(),
            Bound::Positive => v.is_finite() && v > 0.0,
            Bound::NonNegative => v.is_finite() && v >= 0.0,
            Bound::TimeConstant => v >= 0.0,
            Bound::Between(lo, hi) => v.is_finite() && v > lo && v < hi,
            Bound::AtLeast(lo) => v.is_finite() && v >= lo,
            Bound::Within(lo, hi) => v.is_finite() && v >= lo && v <= hi,
            Bound::ZeroOr(lo, hi) => v == 0.0 || (v.is_finite() && v >= lo && v <= hi),
            Bound::OrNever(lo, hi) => v == f64::INFINITY || (v.is_finite() && v >= lo && v <= hi),
        }
    }

    /// What the bound requires, in words.
    pub fn describe(&self, unit: &str) -> String {
        let unit = if unit == "-" { "" } else { unit };
        match *self {
            Bound::Any => "must be a number".into(),
            Bound::Positive => "must be finite and positive".into(),
            Bound::NonNegative => "must be finite and not negative".into(),
            Bound::TimeConstant => "must be 0 (instantaneous), positive, or inf (never)".into(),
            Bound::Between(lo, hi) => format!("must be between {lo} and {hi} {unit}")
                .trim_end()
                .to_string(),
            Bound::Within(lo, hi) => format!("must be from {lo} to {hi} {unit}")
                .trim_end()
                .to_string(),
            Bound::ZeroOr(lo, hi) => format!("must be 0 or from {lo} to {hi} {unit}")
                .trim_end()
                .to_string(),
            Bound::OrNever(lo, hi) => format!("must be from {lo} to {hi} {unit}, or inf (never)")
                .trim_end()
                .to_string(),
            Bound::AtLeast(lo) => format!("must be at least {lo} {unit}")
                .trim_end()
                .to_string(),
        }
    }

    /// The smallest value allowed, if there is one (for FMI `min`).
    pub fn min(&self) -> Option<f64> {
        match *self {
            Bound::Positive | Bound::NonNegative | Bound::TimeConstant => Some(0.0),
            Bound::Between(lo, _)
            | Bound::AtLeast(lo)
            | Bound::Within(lo, _)
            | Bound::OrNever(lo, _) => Some(lo),
            Bound::ZeroOr(..) => Some(0.0),
            Bound::Any => None,
        }
    }

    /// The largest value allowed, if there is one (for FMI `max`).
    pub fn max(&self) -> Option<f64> {
        match *self {
            Bound::Between(_, hi) | Bound::Within(_, hi) | Bound::ZeroOr(_, hi) => Some(hi),
            _ => None,
        }
    }
}

/// One parameter of a parameter struct.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// The field name, also the key in configuration files.
    pub key: &'static str,
    /// SI unit (`"-"` for none).
    pub unit: &'static str,
    /// What values it takes.
    pub kind: Kind,
    /// The range it must lie in.
    pub bound: Bound,
    /// The default as written in the declaration.
    pub default: &'static str,
    /// Meaning.
    pub meaning: &'static str,
    /// Where the default comes from.
    pub source: &'static str,
}

impl ParamSpec {
    /// Checks `value` of this parameter of `section` against its bound.
    pub fn check(&self, section: &str, value: f64) -> Result<(), ConfigError> {
        let integral = !matches!(self.kind, Kind::Integer) || value.fract() == 0.0;
        if self.bound.contains(value) && integral {
            Ok(())
        } else {
            Err(ConfigError::Invalid {
                name: qualified(section, self.key),
                value,
                unit: self.unit,
                reason: if integral {
                    self.bound.describe(self.unit)
                } else {
                    "must be a whole number".into()
                },
            })
        }
    }
}

/// A parameter that cannot be set.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// No numeric parameter of that key.
    #[error("no numeric parameter `{0}`")]
    Unknown(String),
    /// The value does not fit the parameter's kind (a fraction for a whole number).
    #[error("{key} cannot take the value {value}")]
    Value {
        /// The parameter.
        key: &'static str,
        /// The value.
        value: f64,
    },
    /// The configuration has no such section (a `_2` section of the single layout).
    #[error("the configuration has no [{0}] section")]
    NoSection(String),
}

/// `section.key`, or `key` for a top-level parameter.
pub fn qualified(section: &str, key: &str) -> String {
    if section.is_empty() {
        key.to_string()
    } else {
        format!("{section}.{key}")
    }
}

/// A struct declared by [`parameters!`](crate::parameters).
pub trait Parameters: Sized {
    /// Its fields, in declaration order.
    const SPECS: &'static [ParamSpec];

    /// Checks every numeric field against its bound; messages name `section.key`.
    fn validate(&self, section: &str) -> Result<(), ConfigError>;

    /// The value of numeric field `key`.
    fn get_f64(&self, key: &str) -> Option<f64>;

    /// Sets numeric field `key`; an error for an unknown or non-numeric key or a value the
    /// kind cannot take (a fraction for a whole number).
    fn set_f64(&mut self, key: &str, value: f64) -> Result<(), ParamError>;

    /// The spec of field `key`.
    fn spec(key: &str) -> Option<&'static ParamSpec> {
        Self::SPECS.iter().find(|s| s.key == key)
    }
}

/// A parameter struct behind a reference whose type is not known: what a configuration needs
/// to reach its sections by name.
pub trait Section {
    /// [`Parameters::get_f64`].
    fn value(&self, key: &str) -> Option<f64>;
    /// [`Parameters::set_f64`].
    fn set_value(&mut self, key: &str, value: f64) -> Result<(), ParamError>;
    /// [`Parameters::validate`].
    fn check(&self, section: &str) -> Result<(), ConfigError>;
}

impl<T: Parameters> Section for T {
    fn value(&self, key: &str) -> Option<f64> {
        self.get_f64(key)
    }
    fn set_value(&mut self, key: &str, value: f64) -> Result<(), ParamError> {
        self.set_f64(key, value)
    }
    fn check(&self, section: &str) -> Result<(), ConfigError> {
        Parameters::validate(self, section)
    }
}

/// A type a parameter field can have.
pub trait ParamField: Sized {
    /// What values it takes.
    const KIND: Kind;
    /// The value as a number, if it is numeric.
    fn as_f64(&self) -> Option<f64> {
        None
    }
    /// The value of a number, if the type is numeric and can hold it.
    fn from_f64(_: f64) -> Option<Self> {
        None
    }
}

impl ParamField for f64 {
    const KIND: Kind = Kind::Real;
    fn as_f64(&self) -> Option<f64> {
        Some(*self)
    }
    fn from_f64(v: f64) -> Option<Self> {
        Some(v)
    }
}

impl ParamField for usize {
    const KIND: Kind = Kind::Integer;
    fn as_f64(&self) -> Option<f64> {
        Some(*self as f64)
    }
    fn from_f64(v: f64) -> Option<Self> {
        (v >= 0.0 && v.fract() == 0.0 && v < 9.0e15).then_some(v as usize)
    }
}

impl ParamField for String {
    const KIND: Kind = Kind::Text;
}

impl ParamField for Vec<f64> {
    const KIND: Kind = Kind::Table;
}

/// Makes an enum a parameter type: one of the listed names (as serialised).
#[macro_export]
#[doc(hidden)]
macro_rules! choice_parameter {
    ($ty:ty, [$($name:literal),* $(,)?]) => {
        impl $crate::params::ParamField for $ty {
            const KIND: $crate::params::Kind = $crate::params::Kind::Choice(&[$($name),*]);
        }
    };
}

/// Declares a parameter struct: each field with its type, default, unit, bound, meaning and
/// source, once. See the [module docs](crate::params).
///
/// ```
/// use hydrostrut::parameters;
/// use hydrostrut::params::{Bound, Parameters};
/// parameters! {
///     /// A spring.
///     #[derive(Debug, Clone, PartialEq)]
///     pub struct Spring, keys SpringKeys {
///         /// Stiffness `k`.
///         stiffness_n_m: f64 = 1e4, "N/m", Bound::Positive, "spring rate", "assumed";
///     }
/// }
/// let mut s = Spring::default();
/// assert_eq!(Spring::KEYS.stiffness_n_m, "stiffness_n_m");
/// s.set_f64("stiffness_n_m", -1.0).unwrap();
/// let e = s.validate("spring").unwrap_err().to_string();
/// assert!(e.contains("spring.stiffness_n_m") && e.contains("positive"), "{e}");
/// ```
#[macro_export]
macro_rules! parameters {
    (
        $(#[$meta:meta])*
        pub struct $name:ident, keys $keys:ident {
            $(
                $(#[doc = $doc:literal])*
                $field:ident : $ty:ty = $default:expr, $unit:literal, $bound:expr,
                    $meaning:literal, $source:literal;
            )*
        }
    ) => {
        $(#[$meta])*
        pub struct $name {
            $(
                $(#[doc = $doc])*
                #[doc = ""]
                #[doc = concat!("Unit: `", $unit, "`. Default: `", stringify!($default), "`. Source: ", $source, ".")]
                pub $field: $ty,
            )*
        }

        #[doc = concat!("The key of each field of [`", stringify!($name), "`].")]
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub struct $keys {
            $(
                #[doc = concat!("`", stringify!($field), "`")]
                pub $field: &'static str,
            )*
        }

        impl $name {
            /// The key of each field.
            pub const KEYS: $keys = $keys { $( $field: stringify!($field), )* };
        }

        impl Default for $name {
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        impl $crate::params::Parameters for $name {
            const SPECS: &'static [$crate::params::ParamSpec] = &[
                $(
                    $crate::params::ParamSpec {
                        key: stringify!($field),
                        unit: $unit,
                        kind: <$ty as $crate::params::ParamField>::KIND,
                        bound: $bound,
                        default: stringify!($default),
                        meaning: $meaning,
                        source: $source,
                    },
                )*
            ];

            fn validate(&self, section: &str) -> Result<(), $crate::error::ConfigError> {
                let mut k = 0;
                $(
                    if let Some(v) = $crate::params::ParamField::as_f64(&self.$field) {
                        <Self as $crate::params::Parameters>::SPECS[k].check(section, v)?;
                    }
                    k += 1;
                )*
                let _ = k;
                Ok(())
            }

            fn get_f64(&self, key: &str) -> Option<f64> {
                $(
                    if key == stringify!($field) {
                        return $crate::params::ParamField::as_f64(&self.$field);
                    }
                )*
                None
            }

            fn set_f64(&mut self, key: &str, value: f64) -> Result<(), $crate::params::ParamError> {
                $(
                    if key == stringify!($field) {
                        return match <$ty as $crate::params::ParamField>::from_f64(value) {
                            Some(v) => {
                                self.$field = v;
                                Ok(())
                            }
                            None => Err($crate::params::ParamError::Value {
                                key: stringify!($field),
                                value,
                            }),
                        };
                    }
                )*
                Err($crate::params::ParamError::Unknown(key.to_string()))
            }
        }
    };
}
