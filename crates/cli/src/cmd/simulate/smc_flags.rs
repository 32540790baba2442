//! The `--smc-…` flags of `mrdamp simulate`: the sliding mode's settings
//! (`SlidingModeSettings`, Table 6.2 by default), checked by `mrdamp_scenario::resolve`.

use mrdamp_scenario::SmcArgs;

/// Sliding-mode settings; each flag left out keeps its Table 6.2 value.
#[derive(Debug, Default, clap::Args)]
pub struct SmcFlags {
    /// Sliding-surface slope λ (1/s), ≥ 0 (Table 6.2: 120).
    #[arg(long, allow_negative_numbers = true)]
    pub smc_lambda: Option<f64>,
    /// Mass-uncertainty bound μ, ≥ 1 (Table 6.2: 1.25).
    #[arg(long, allow_negative_numbers = true)]
    pub smc_mu: Option<f64>,
    /// Reaching-condition constant φ (m/s²), ≥ 0 (Table 6.2: 1).
    #[arg(long, allow_negative_numbers = true)]
    pub smc_phi: Option<f64>,
    /// Boundary-layer width Φ (m/s), > 0 (Table 6.2: 1).
    #[arg(long, allow_negative_numbers = true)]
    pub smc_boundary: Option<f64>,
    /// Reference skyhook damping c_s,ref (N·s/m), > 0 (Table 6.2: 128625).
    #[arg(long, allow_negative_numbers = true)]
    pub smc_c_ref: Option<f64>,
    /// Reference stiffness k_s,ref (N/m), > 0 (Table 6.2: 50000).
    #[arg(long, allow_negative_numbers = true)]
    pub smc_k_ref: Option<f64>,
    /// Nominal body mass m_b0 (kg), > 0 (Table 6.2: 200).
    #[arg(long, allow_negative_numbers = true)]
    pub smc_m0: Option<f64>,
    /// Reference-model mass m_b,ref (kg), > 0 (Table 6.2: 200).
    #[arg(long, allow_negative_numbers = true)]
    pub smc_m_ref: Option<f64>,
}

impl SmcFlags {
    /// The settings as the library takes them (validated there, errors naming these flags).
    pub fn settings(&self) -> SmcArgs {
        SmcArgs {
            lambda: self.smc_lambda,
            mu: self.smc_mu,
            phi: self.smc_phi,
            boundary: self.smc_boundary,
            c_ref: self.smc_c_ref,
            k_ref: self.smc_k_ref,
            m_0: self.smc_m0,
            m_ref: self.smc_m_ref,
        }
    }
}
