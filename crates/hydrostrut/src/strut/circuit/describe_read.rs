//! Reading a described circuit's elements field by field against their kinds' tables
//! ([`super::describe::ELEMENT_KINDS`]): an unknown kind, an unknown or missing field and a value
//! of the wrong type are each refused with the element's kind and the field's name. (serde's
//! tagged enums would buffer the element and report only "invalid value" at the branch.)

use super::describe::{
    DamperElement, Element, Group, PackElement, ProportionalElement, ReliefElement, SealElement,
    ShimPackElement, ShutOffElement, SolenoidElement, ELEMENT_KINDS, MAX_DEPTH, MAX_GROUP,
    MAX_ROWS,
};
use crate::params::{Kind, Parameters};
use crate::valve::Normally;
use std::collections::BTreeMap;

/// Any value a file may hold (a boolean or a string only to be named in a message).
#[derive(Debug, Clone, serde::Deserialize)]
#[allow(dead_code)]
#[serde(untagged)]
enum Raw {
    Int(i64),
    Float(f64),
    Bool(bool),
    Str(String),
    List(Vec<Raw>),
    Map(BTreeMap<String, Raw>),
}

impl Raw {
    fn what(&self) -> &'static str {
        match self {
            Raw::Int(_) | Raw::Float(_) => "a number",
            Raw::Bool(_) => "a boolean",
            Raw::Str(_) => "a string",
            Raw::List(_) => "a list",
            Raw::Map(_) => "a table",
        }
    }
}

impl<'de> serde::Deserialize<'de> for Element {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let m = BTreeMap::<String, Raw>::deserialize(d)?;
        element(&m, 0).map_err(serde::de::Error::custom)
    }
}

/// The element in table `m`, nested `depth` groups deep.
fn element(m: &BTreeMap<String, Raw>, depth: usize) -> Result<Element, String> {
    let kinds: Vec<&str> = ELEMENT_KINDS.iter().map(|k| k.0).collect();
    let kind = match m.get("kind") {
        Some(Raw::Str(k)) => k.as_str(),
        Some(other) => {
            return Err(format!(
                "an element's kind is {}, not a string",
                other.what()
            ))
        }
        None => {
            return Err(format!(
                "an element without its kind (one of {})",
                kinds.join(", ")
            ))
        }
    };
    let (kind, _, specs) = ELEMENT_KINDS.iter().find(|k| k.0 == kind).ok_or_else(|| {
        format!(
            "unknown element kind `{kind}` (one of {})",
            kinds.join(", ")
        )
    })?;
    for key in m.keys().filter(|k| *k != "kind") {
        if !specs.iter().any(|s| s.key == key) {
            let fields: Vec<&str> = specs.iter().map(|s| s.key).collect();
            return Err(format!(
                "{kind}.{key} is not a field of a {kind} element (its fields: {})",
                fields.join(", ")
            ));
        }
    }
    let field = |key: &str| {
        m.get(key)
            .ok_or_else(|| format!("{kind} element without its field {kind}.{key}"))
    };
    Ok(match *kind {
        "orifice" => Element::Orifice(numbers(kind, m)?),
        "pack" => Element::Pack(PackElement {
            flow_m3_s: table(kind, "flow_m3_s", field("flow_m3_s")?)?,
            drop_pa: table(kind, "drop_pa", field("drop_pa")?)?,
        }),
        "damper" => Element::Damper(DamperElement {
            velocity_m_s: table(kind, "velocity_m_s", field("velocity_m_s")?)?,
            force_n: table(kind, "force_n", field("force_n")?)?,
        }),
        "shim_pack" => Element::ShimPack(numbers::<ShimPackElement>(kind, m)?),
        "relief" => Element::Relief(numbers::<ReliefElement>(kind, m)?),
        "seal" => Element::Seal(numbers::<SealElement>(kind, m)?),
        "shut_off" => Element::ShutOff(numbers::<ShutOffElement>(kind, m)?),
        "solenoid" => {
            let mut e: SolenoidElement = numbers(kind, m)?;
            e.normally = match field("normally")? {
                Raw::Str(s) if s == "open" => Normally::Open,
                Raw::Str(s) if s == "closed" => Normally::Closed,
                other => {
                    return Err(format!(
                        "{kind}.normally must be \"open\" or \"closed\", not {}",
                        other.what()
                    ))
                }
            };
            Element::Solenoid(e)
        }
        "proportional" => Element::Proportional(numbers::<ProportionalElement>(kind, m)?),
        _ => {
            // a group
            if depth >= MAX_DEPTH {
                return Err(format!("groups nest at most {MAX_DEPTH} deep"));
            }
            let list = match field("elements")? {
                Raw::List(l) => l,
                other => return Err(format!("{kind}.elements is {}, not a list", other.what())),
            };
            if list.is_empty() || list.len() > MAX_GROUP {
                return Err(format!(
                    "a {kind} group holds 1 to {MAX_GROUP} elements, not {}",
                    list.len()
                ));
            }
            let mut elements = Vec::with_capacity(list.len());
            for (k, e) in list.iter().enumerate() {
                match e {
                    Raw::Map(inner) => elements.push(
                        element(inner, depth + 1)
                            .map_err(|m| format!("{kind} element {}: {m}", k + 1))?,
                    ),
                    other => {
                        return Err(format!(
                            "{kind} element {} is {}, not an element's table",
                            k + 1,
                            other.what()
                        ))
                    }
                }
            }
            let g = Group { elements };
            if *kind == "series" {
                Element::Series(g)
            } else {
                Element::Parallel(g)
            }
        }
    })
}

/// The numeric fields of a `kind` element from `m`, each set through the table (a fraction
/// for a whole number refused); its other fields keep their defaults for the caller to set.
fn numbers<T: Parameters + Default>(kind: &str, m: &BTreeMap<String, Raw>) -> Result<T, String> {
    let mut t = T::default();
    for spec in T::SPECS {
        if !matches!(spec.kind, Kind::Real | Kind::Integer) {
            continue;
        }
        let v = match m.get(spec.key) {
            Some(Raw::Float(v)) => *v,
            Some(Raw::Int(v)) => *v as f64,
            Some(other) => {
                return Err(format!(
                    "{kind}.{} must be a number [{}], not {}",
                    spec.key,
                    spec.unit,
                    other.what()
                ))
            }
            None => {
                return Err(format!(
                    "{kind} element without its field {kind}.{}",
                    spec.key
                ))
            }
        };
        t.set_f64(spec.key, v)
            .map_err(|e| format!("{kind}.{} cannot take the value {v} ({e})", spec.key))?;
    }
    Ok(t)
}

/// A column of numbers, 2 to [`MAX_ROWS`] rows.
fn table(kind: &str, key: &str, v: &Raw) -> Result<Vec<f64>, String> {
    let list = match v {
        Raw::List(l) => l,
        other => {
            return Err(format!(
                "{kind}.{key} must be a list of numbers, not {}",
                other.what()
            ))
        }
    };
    if list.len() < 2 || list.len() > MAX_ROWS {
        return Err(format!(
            "{kind}.{key} holds 2 to {MAX_ROWS} rows, not {}",
            list.len()
        ));
    }
    list.iter()
        .enumerate()
        .map(|(k, x)| match x {
            Raw::Float(v) => Ok(*v),
            Raw::Int(v) => Ok(*v as f64),
            other => Err(format!(
                "{kind}.{key} row {} must be a number, not {}",
                k + 1,
                other.what()
            )),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::strut::circuit::describe::OrificeElement;

    fn raw(pairs: &[(&str, Raw)]) -> BTreeMap<String, Raw> {
        pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.clone()))
            .collect()
    }

    #[test]
    fn fields_are_read_by_name_and_refused_by_name() {
        let ok = raw(&[
            ("kind", Raw::Str("orifice".into())),
            ("area_m2", Raw::Float(1e-5)),
            ("discharge_coefficient", Raw::Float(0.7)),
            ("laminar_pa_s_m3", Raw::Int(0)),
        ]);
        assert_eq!(
            element(&ok, 0).unwrap(),
            Element::Orifice(OrificeElement {
                area_m2: 1e-5,
                discharge_coefficient: 0.7,
                laminar_pa_s_m3: 0.0
            })
        );
        let mut wrong = ok.clone();
        wrong.insert("area_m2".into(), Raw::Str("x".into()));
        let e = element(&wrong, 0).unwrap_err();
        assert!(
            e.contains("orifice.area_m2 must be a number [m2], not a string"),
            "{e}"
        );
        let mut extra = ok.clone();
        extra.insert("mass_kg".into(), Raw::Float(1.0));
        assert!(element(&extra, 0)
            .unwrap_err()
            .contains("orifice.mass_kg is not a field"));
        let mut missing = ok;
        missing.remove("discharge_coefficient");
        assert!(element(&missing, 0)
            .unwrap_err()
            .contains("without its field orifice.discharge_coefficient"));
        let shut = raw(&[
            ("kind", Raw::Str("shut_off".into())),
            ("control", Raw::Int(-1)),
            (ShutOffElement::KEYS.pull_in_a, Raw::Float(0.75)),
        ]);
        let e = element(&shut, 0).unwrap_err();
        assert!(
            e.contains("shut_off.control cannot take the value -1"),
            "{e}"
        );
    }
}
