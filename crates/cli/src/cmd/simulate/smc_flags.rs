//! The `--smc-…` flags of `mrdamp simulate`: the sliding mode's settings
//! ([`SlidingModeSettings`], Table 6.2 by default).

use mrdamp_scenario::{SlidingModeSettings, Suspension, SystemKind};

use crate::error::CliError;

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
    /// The settings, validated; a bad value is a usage error naming its flag and range.
    pub fn settings(&self) -> Result<SlidingModeSettings, CliError> {
        let mut s = SlidingModeSettings::table_6_2();
        let fields: [(&str, Option<f64>, &mut f64); 8] = [
            ("--smc-lambda", self.smc_lambda, &mut s.lambda),
            ("--smc-mu", self.smc_mu, &mut s.mu),
            ("--smc-phi", self.smc_phi, &mut s.phi),
            ("--smc-boundary", self.smc_boundary, &mut s.boundary),
            ("--smc-c-ref", self.smc_c_ref, &mut s.c_ref),
            ("--smc-k-ref", self.smc_k_ref, &mut s.k_ref),
            ("--smc-m0", self.smc_m0, &mut s.m_0),
            ("--smc-m-ref", self.smc_m_ref, &mut s.m_ref),
        ];
        for (_, value, slot) in fields {
            if let Some(v) = value {
                *slot = v;
            }
        }
        s.validate().map_err(|e| match e {
            mrdamp_core::Error::InvalidParameter { field, value, expected } => {
                let flag = match field.as_str() {
                    "m_0" => "--smc-m0".to_string(),
                    other => format!("--smc-{}", other.replace('_', "-")),
                };
                CliError::usage(&flag, value, expected)
            }
            other => CliError::from_core(other, &[]),
        })?;
        Ok(s)
    }

    /// The settings for a run with these suspensions: an error when a flag is given but no
    /// suspension uses the sliding mode.
    pub fn for_run(
        &self,
        suspension: Suspension,
        base: Option<Suspension>,
    ) -> Result<SlidingModeSettings, CliError> {
        let smc = |s: Suspension| matches!(s, Suspension::Controlled(SystemKind::Smc, _));
        if self.any() && !(smc(suspension) || base.is_some_and(smc)) {
            return Err(CliError::usage(
                "--smc-*",
                suspension,
                "applies only when --suspension or --base is smc+DAMPER",
            ));
        }
        self.settings()
    }

    /// Whether any flag was given.
    fn any(&self) -> bool {
        [
            self.smc_lambda,
            self.smc_mu,
            self.smc_phi,
            self.smc_boundary,
            self.smc_c_ref,
            self.smc_k_ref,
            self.smc_m0,
            self.smc_m_ref,
        ]
        .iter()
        .any(Option::is_some)
    }
}
