//! `pgame study`: the paper's Tables I–III (`tables.rs`), the highway study (`highway.rs`)
//! and the avoidability check of a table's collisions. Both studies take the same
//! arguments (`args.rs`) and import nothing of each other.

mod args;
mod highway;
mod tables;

use anyhow::{bail, Result};

pub use args::StudyArgs;

pub fn run(args: StudyArgs) -> Result<()> {
    if let Some(dir) = args.check_avoidable.clone() {
        return tables::check_avoidable(&args, &dir);
    }
    if args.episodes == 0 {
        bail!("--episodes must be at least 1 (got 0)");
    }
    if args.highway {
        return highway::run(&args);
    }
    tables::run(args)
}
