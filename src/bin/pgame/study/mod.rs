//! `pgame study`: the paper's Tables I–III (`tables.rs`), the highway study (`highway.rs`),
//! the junction study on a map (`junction.rs`), the on-ramp study on a map (`on_ramp.rs`),
//! the avoidability check of a table's collisions, and `pgame study merge` (`merge.rs`) of a
//! table's shards. Both studies take the same arguments (`args.rs`) and import nothing of
//! each other; a table's output directory (manifest, resumable `episodes.csv`, table files)
//! is `outputs.rs`.

mod args;
mod columns;
mod highway;
mod junction;
mod merge;
mod on_ramp;
mod outputs;
mod tables;

use anyhow::{bail, Result};

pub use args::StudyArgs;

pub fn run(args: StudyArgs) -> Result<()> {
    if let Some(args::StudyCommand::Merge(m)) = &args.command {
        return merge::run(m);
    }
    if let Some(dir) = args.check_avoidable.clone() {
        return tables::check_avoidable(&args, &dir);
    }
    if args.episodes == 0 {
        bail!("--episodes must be at least 1 (got 0)");
    }
    if args.junction_map.is_some() {
        return junction::run(&args);
    }
    if args.on_ramp_map.is_some() {
        return on_ramp::run(&args);
    }
    if args.highway {
        if args.shard.is_some() {
            bail!("--shard is for the tables (--table N); run the highway study's ranges with --first and --episodes");
        }
        return highway::run(&args);
    }
    tables::run(args)
}
