//! The arguments of `pgame study`, shared by the tables and the highway study.

use anyhow::{Context, Result};
use pgame::study::shard::Shard;
use std::path::{Path, PathBuf};

/// `pgame study`'s subcommands.
#[derive(clap::Subcommand)]
pub enum StudyCommand {
    /// Merge the outputs of shards of one table study (`--shard I/N` runs, or any runs of
    /// adjacent ranges) into the outputs of the whole range, as if it had run at once:
    /// table.md/csv/json, collisions.csv, episodes.csv, the replays and manifest.json.
    /// Refuses outputs of different commits, seeds, methods or settings, unfinished ones,
    /// and overlapping or missing ranges, naming them. Merging again gives the same files.
    Merge(MergeArgs),
}

#[derive(clap::Args)]
pub struct MergeArgs {
    /// Output directories of the shards (in any order).
    #[arg(required = true, value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// Directory of the merged outputs (created if missing; not one of the inputs).
    #[arg(long)]
    pub out: PathBuf,
}

fn parse_shard(text: &str) -> Result<Shard, String> {
    Shard::parse(text).map_err(|e| e.to_string())
}

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct StudyArgs {
    #[command(subcommand)]
    pub command: Option<StudyCommand>,
    /// Which table of the paper: 1, 2 or 3 (required unless --check-avoidable or --highway).
    #[arg(long)]
    pub table: Option<u32>,
    /// The highway study instead of a table (see `pgame::study::highway`).
    #[arg(long, conflicts_with = "table", requires = "density")]
    pub highway: bool,
    /// The junction study instead of a table: the ego through a junction of this map
    /// (`.xml` CommonRoad, `.osm` Lanelet2, `.xodr` OpenDRIVE) among IDM drivers obeying its
    /// rules, driven by the planner and by the same IDM driver (see `pgame::study::junction`).
    #[arg(long, value_name = "MAP", conflicts_with_all = ["table", "highway"])]
    pub junction_map: Option<PathBuf>,
    /// The on-ramp study instead of a table: the ego on an acceleration lane of this map
    /// merging into motorway traffic before the lane ends, driven by the planner and by the
    /// IDM/MOBIL driver (see `pgame::study::on_ramp`).
    #[arg(long, value_name = "MAP", conflicts_with_all = ["table", "highway", "junction_map"])]
    pub on_ramp_map: Option<PathBuf>,
    /// On-ramp study: which acceleration lane of the map (0: the first by the id of its end).
    #[arg(long, default_value_t = 0, requires = "on_ramp_map")]
    pub on_ramp: usize,
    /// Junction study: which junction of the map (0: the one with the most lanelets).
    #[arg(long, default_value_t = 0, requires = "junction_map")]
    pub junction: usize,
    /// Junction study: vehicles besides the ego (default 4, the paper's intersection).
    #[arg(long, requires = "junction_map")]
    pub vehicles: Option<usize>,
    /// Highway study: carriageway flow, veh/h (all three lanes).
    #[arg(long)]
    pub density: Option<f64>,
    /// Situations per column (paper: 5000).
    #[arg(long, default_value_t = 5000)]
    pub episodes: usize,
    /// Seed of the situations (situation k of seed S is the same whatever --jobs).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// First situation: run situations FIRST..FIRST+EPISODES (e.g. a held-out range for a
    /// tuning done on 0..5000).
    #[arg(long, default_value_t = 0)]
    pub first: u64,
    /// Output directory (created if missing; required unless --check-avoidable).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Run only shard I of N (I from 0, as Kubernetes' JOB_COMPLETION_INDEX and Slurm's
    /// SLURM_ARRAY_TASK_ID count) of the situations FIRST..FIRST+EPISODES: a contiguous block
    /// (the first EPISODES % N shards one situation longer). Each shard writes its own --out;
    /// `pgame study merge` joins them into the table of the whole range (tables only).
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    pub shard: Option<Shard>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Base intersection scenario whose initial positions the situations vary.
    #[arg(long, default_value = "params/scenarios/intersection.yaml")]
    pub scenario: PathBuf,
    /// Trained double-DQN weights (Table III).
    #[arg(long, default_value = "assets/dqn/ddqn.safetensors")]
    pub weights: PathBuf,
    /// Hidden width of the DQN (must match the weights).
    #[arg(long, default_value_t = 64)]
    pub hidden: usize,
    /// Only the columns of these methods (finite_pfo, continuous_pfo, continuous_brd, pcca,
    /// dqn, and the envelope egos finite_pfo_rss, continuous_pfo_rss, continuous_brd_rss),
    /// comma separated; default: every column of the table.
    #[arg(long, value_delimiter = ',')]
    pub methods: Vec<String>,
    /// Episode length, s (paper tables: 12; highway study: 60).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Highway study: lane width, m (default 5, the paper's; motorways: 3.5 or 3.75).
    #[arg(long, requires = "highway")]
    pub lane_width: Option<f64>,
    /// Highway study: share of the traffic that does not react to anything (constant speed
    /// and lane), in [0, 1] (default 0.05).
    #[arg(long, requires = "highway")]
    pub inattentive_share: Option<f64>,
    /// PCCA: safe distance D of the barrier, m, between the centres of the discs covering
    /// the bodies, or between the vehicles' centres with --pcca-centres (default: the
    /// library's).
    #[arg(long)]
    pub pcca_safe_distance: Option<f64>,
    /// PCCA: constrain the vehicles' centre distance, as the source does, instead of their
    /// footprints (then pass --pcca-safe-distance too: the study's tuning was 9 m).
    #[arg(long)]
    pub pcca_centres: bool,
    /// PCCA: pole lambda of the exponential barrier, 1/s (default: the library's).
    #[arg(long)]
    pub pcca_lambda: Option<f64>,
    /// PCCA: gain of the nominal speed-tracking input, 1/s (default: the library's).
    #[arg(long)]
    pub pcca_speed_gain: Option<f64>,
    /// RSS parameters (a YAML map of `EnvelopeParams` fields; absent fields keep their
    /// defaults) of the `*_rss` egos' envelope, and the standard every column's
    /// `ego_at_fault_collisions` is judged by. Default: the library's defaults.
    #[arg(long)]
    pub envelope: Option<PathBuf>,
    /// Instead of running a table: for every collision listed in DIR/collisions.csv (a
    /// study's output, run with the same --seed, --scenario and --envelope), search the ego's
    /// action sequences in that replay for one that avoids it (exhaustive for traffic that
    /// ignores the ego, re-simulated deviations for NE traffic; see
    /// `pgame::study::avoidable`). Writes DIR/avoidability.csv.
    #[arg(long, value_name = "DIR")]
    pub check_avoidable: Option<PathBuf>,
    /// Write a replay scenario for every situation of every column, not only for collisions
    /// (to look at an episode in `pgame simulate`, e.g. one `episodes.csv` shows slow)
    #[arg(long)]
    pub replay_all: bool,
}

/// Creates `dir` and proves it is writable before any work is done.
pub fn prepare_out_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create output directory {}", dir.display()))?;
    let probe = dir.join(".pgame-write-test");
    std::fs::write(&probe, b"")
        .with_context(|| format!("output directory {} is not writable", dir.display()))?;
    std::fs::remove_file(&probe).ok();
    Ok(())
}
