//! The subcommands a lean build leaves out (`simulate`, `replay`, `study`, `train-rl` need
//! the cargo features `studies` and `figures`): they stay in `pgame --help`, take whatever
//! arguments they are given, and end with an error that says how to get the full CLI, so a
//! user of the demo's build learns what to build instead of reading "unrecognized
//! subcommand".

use anyhow::{bail, Result};

/// Any arguments of a subcommand that is not in this build.
#[derive(Debug, clap::Args)]
pub struct NeedsFullBuild {
    #[arg(trailing_var_arg = true, allow_hyphen_values = true, hide = true)]
    _args: Vec<String>,
}

impl NeedsFullBuild {
    /// The error of `pgame <subcommand>` in a lean build.
    pub fn refuse(&self, subcommand: &str) -> Result<()> {
        bail!(
            "`pgame {subcommand}` is not in this build of pgame: it needs the cargo features \
             `studies` and `figures` (this one was built without them, as \
             launch_scripts/demo.sh builds it); the full CLI: \
             cargo build --release --locked --bin pgame"
        )
    }
}
