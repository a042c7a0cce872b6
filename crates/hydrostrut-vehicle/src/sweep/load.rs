//! A sweep from its files: the spec, and the vehicle and strut files it names (relative to the
//! spec), with the strut's data files; and the sweep's identity, a hash of those texts, of the
//! data loaded from the files they name (valve maps, friction tables, or the embedded defaults)
//! and of the package's version, that results, journals and shards carry so that two sweeps,
//! or one before and after an edit of its data, are never mixed. The one loader of the
//! command line and the Python package (behind the default `io` feature).

use super::spec::ModelKind;
use super::{spec, Sweep, SweepVehicle};
use crate::config::{self as vconfig, VehicleConfig};
use crate::full::config::{self as full_config, FullConfig};
use hydrostrut::config::StrutConfig;
use std::path::{Path, PathBuf};

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0100_0000_01b3;

/// FNV-1a, 64 bits, over the parts (each ended by a zero byte).
pub fn fnv1a(parts: &[&str]) -> u64 {
    let mut h = FNV_OFFSET;
    for p in parts {
        for b in p.bytes().chain([0u8]) {
            h ^= u64::from(b);
            h = h.wrapping_mul(FNV_PRIME);
        }
    }
    h
}

/// FNV-1a, 64 bits, of `bytes` (a journal record's check).
pub fn fnv1a_bytes(bytes: &[u8]) -> u64 {
    bytes.iter().fold(FNV_OFFSET, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(FNV_PRIME)
    })
}

fn read(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))
}

/// The sweep of the spec at `path` and its identity.
pub fn load(path: &Path) -> Result<(Sweep, u64), String> {
    let text = read(path)?;
    let s = spec::parse(&text, &path.display().to_string())?;
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let (vehicle, vtext): (SweepVehicle, String) = match &s.vehicle {
        Some(f) => {
            let p = dir.join(f);
            let t = read(&p)?;
            let source = p.display().to_string();
            let v = match s.model {
                ModelKind::Quarter => vconfig::parse(&t, &source).map(SweepVehicle::from),
                ModelKind::Full => full_config::parse(&t, &source).map(SweepVehicle::from),
            };
            (v.map_err(|e| e.to_string())?, t)
        }
        None => match s.model {
            ModelKind::Quarter => (VehicleConfig::default().into(), String::new()),
            ModelKind::Full => (FullConfig::default().into(), String::new()),
        },
    };
    let (strut, sdir, stext) = match &s.strut {
        Some(f) => {
            let p = dir.join(f);
            let (c, d) = hydrostrut::io::load_config(Some(&p)).map_err(|e| e.to_string())?;
            (c, d, read(&p)?)
        }
        None => (
            StrutConfig::full_layout(),
            PathBuf::from("."),
            String::new(),
        ),
    };
    let data = hydrostrut::io::load_data(&strut, &sdir).map_err(|e| e.to_string())?;
    // the identity: the texts, the data the runs read (every valve map and friction table, as
    // loaded, the embedded defaults too) and the version that runs them
    // and the recorded roads (`profile:FILE`, relative to the spec) by their bytes
    let mut bases = Vec::new();
    let mut profiles = String::new();
    for r in &s.run.roads {
        let (b, bytes) = crate::road::profile_file::base(r, dir)
            .map_err(|e| format!("{}: road {r}: {e}", path.display()))?;
        if let Some(bytes) = bytes {
            profiles.push_str(&format!("{r}:{:016x};", fnv1a_bytes(&bytes)));
        }
        bases.push(b);
    }
    let content = format!("{:?}", data);
    let id = fnv1a(&[
        &text,
        &vtext,
        &stext,
        &content,
        &profiles,
        env!("CARGO_PKG_VERSION"),
    ]);
    let sweep = Sweep::with_roads(s, bases, vehicle, strut, data)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((sweep, id))
}
