//! `hydrostrut gas`: nitrogen properties at a state.

use anyhow::{bail, Result};
use clap::Args;
use hydrostrut::gas::{Nitrogen, Volume};

/// Arguments of `hydrostrut gas`.
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("volume").required(true).args(["density", "specific_volume"])))]
pub struct GasArgs {
    /// Temperature, K.
    #[arg(long)]
    temperature: f64,
    /// Density, kg/m3.
    #[arg(long)]
    density: Option<f64>,
    /// Specific volume, m3/kg.
    #[arg(long)]
    specific_volume: Option<f64>,
    /// Print JSON (`pressure_pa`, `cv_j_kg_k`, `cv0_j_kg_k`, `dp_dt_pa_k`, ...).
    #[arg(long)]
    json: bool,
}

pub fn run(a: GasArgs) -> Result<()> {
    let volume = match (a.density, a.specific_volume) {
        (Some(rho), None) => Volume::Density(rho),
        (None, Some(v)) => Volume::SpecificVolume(v),
        _ => bail!("give either --density or --specific-volume"),
    };
    let g = Nitrogen::default().at(a.temperature, volume)?;
    let v = g.specific_volume_m3_kg;
    if a.json {
        let j = serde_json::json!({
            "temperature_k": a.temperature,
            "specific_volume_m3_kg": v,
            "density_kg_m3": 1.0 / v,
            "pressure_pa": g.pressure_pa,
            "cv_j_kg_k": g.cv_j_kg_k,
            "cv0_j_kg_k": g.cv0_j_kg_k,
            "dp_dt_pa_k": g.dp_dt_pa_k,
            "dp_dv_pa_kg_m3": g.dp_dv_pa_kg_m3,
        });
        say!("{}", serde_json::to_string_pretty(&j)?);
    } else {
        say!(
            "nitrogen (BWR, Cooper & Goldfrank) at T = {} K, v = {:.6e} m3/kg ({:.4} kg/m3):",
            a.temperature,
            v,
            1.0 / v
        );
        say!("  pressure      P         = {:.6e} Pa", g.pressure_pa);
        say!("  heat capacity c_v       = {:.4} J/(kg K)", g.cv_j_kg_k);
        say!("  ideal-gas     c_v0      = {:.4} J/(kg K)", g.cv0_j_kg_k);
        say!("  (dP/dT)_v               = {:.6e} Pa/K", g.dp_dt_pa_k);
        say!(
            "  (dP/dv)_T               = {:.6e} Pa kg/m3",
            g.dp_dv_pa_kg_m3
        );
    }
    Ok(())
}
