//! `pgame`: the command-line edge over the library (scenarios, figures, studies, benchmarks,
//! DDS inspection). Each subcommand lives in its own module next to this file.
//!
//! The full CLI needs the cargo features `studies` and `figures` (the default build). A
//! lean build (`--no-default-features --features ros`, what `launch_scripts/demo.sh`
//! builds) keeps `info`, `bench` and `topic`; its other subcommands are listed and say which
//! features they need instead of running.

mod bench;
mod maps;
#[cfg(all(feature = "studies", feature = "figures"))]
mod replay;
#[cfg(all(feature = "studies", feature = "figures"))]
mod simulate;
#[cfg(all(feature = "studies", feature = "figures"))]
mod simulate_map;
#[cfg(all(feature = "studies", feature = "figures"))]
mod study;
#[cfg(all(feature = "studies", feature = "figures"))]
mod train_rl;
#[cfg(not(all(feature = "studies", feature = "figures")))]
mod unavailable;

use clap::{Parser, Subcommand};

#[cfg(feature = "ros")]
mod topic;

#[derive(Parser)]
#[command(
    name = "pgame",
    version,
    about = "Potential-game decision making for autonomous driving"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[cfg(not(all(feature = "studies", feature = "figures")))]
use unavailable::{
    NeedsFullBuild as ReplayArgs, NeedsFullBuild as SimulateArgs, NeedsFullBuild as StudyArgs,
    NeedsFullBuild as TrainRlArgs,
};
#[cfg(all(feature = "studies", feature = "figures"))]
use {replay::ReplayArgs, simulate::SimulateArgs, study::StudyArgs, train_rl::TrainRlArgs};

#[derive(Subcommand)]
enum Command {
    /// Print the built-in default parameters of a game as a quick smoke check.
    Info,
    /// Benchmark the solvers on random situations (decision time and solution quality).
    Bench(bench::BenchArgs),
    /// Run one scenario episode; write summary.json, log.csv and figures.
    Simulate(Box<SimulateArgs>),
    /// Drive a CommonRoad scenario's planning problem through its recorded traffic; write
    /// result.json, log.csv, the CommonRoad solution file and figures.
    Replay(ReplayArgs),
    /// Reproduce one of the paper's Tables I-III (Monte Carlo over random situations).
    Study(Box<StudyArgs>),
    /// Train the double-DQN baseline against IDM traffic; write its weights and learning curve.
    TrainRl(TrainRlArgs),
    /// List, echo or relay the ROS 2 topics on ROS_DOMAIN_ID (no ROS installation needed).
    #[cfg(feature = "ros")]
    Topic(topic::Args),
}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    // `pgame topic` installs the ROS edge's logger (pgame's messages, not the DDS transport's).
    #[cfg(feature = "ros")]
    let own_logger = matches!(cli.command, Command::Topic(_));
    #[cfg(not(feature = "ros"))]
    let own_logger = false;
    if !own_logger {
        env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("info")).init();
    }
    match cli.command {
        Command::Info => {
            println!("{:#?}", pgame::game::GameConfig::default());
            Ok(())
        }
        Command::Bench(args) => bench::run(args),
        #[cfg(all(feature = "studies", feature = "figures"))]
        Command::Simulate(args) => simulate::run(*args),
        #[cfg(all(feature = "studies", feature = "figures"))]
        Command::Replay(args) => replay::run(args),
        #[cfg(all(feature = "studies", feature = "figures"))]
        Command::Study(args) => study::run(*args),
        #[cfg(all(feature = "studies", feature = "figures"))]
        Command::TrainRl(args) => train_rl::run(args),
        #[cfg(not(all(feature = "studies", feature = "figures")))]
        Command::Simulate(args) => args.refuse("simulate"),
        #[cfg(not(all(feature = "studies", feature = "figures")))]
        Command::Replay(args) => args.refuse("replay"),
        #[cfg(not(all(feature = "studies", feature = "figures")))]
        Command::Study(args) => args.refuse("study"),
        #[cfg(not(all(feature = "studies", feature = "figures")))]
        Command::TrainRl(args) => args.refuse("train-rl"),
        #[cfg(feature = "ros")]
        Command::Topic(args) => topic::run(args),
    }
}
