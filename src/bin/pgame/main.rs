//! `pgame`: the command-line edge over the library (scenarios, figures, studies, benchmarks,
//! DDS inspection). Each subcommand lives in its own module next to this file.

mod bench;
mod maps;
mod replay;
mod simulate;
mod simulate_map;
mod study;
mod train_rl;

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

#[derive(Subcommand)]
enum Command {
    /// Print the built-in default parameters of a game as a quick smoke check.
    Info,
    /// Benchmark the solvers on random situations (decision time and solution quality).
    Bench(bench::BenchArgs),
    /// Run one scenario episode; write summary.json, log.csv and figures.
    Simulate(simulate::SimulateArgs),
    /// Drive a CommonRoad scenario's planning problem through its recorded traffic; write
    /// result.json, log.csv, the CommonRoad solution file and figures.
    Replay(replay::ReplayArgs),
    /// Reproduce one of the paper's Tables I-III (Monte Carlo over random situations).
    Study(Box<study::StudyArgs>),
    /// Train the double-DQN baseline against IDM traffic; write its weights and learning curve.
    TrainRl(train_rl::TrainRlArgs),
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
        Command::Simulate(args) => simulate::run(args),
        Command::Replay(args) => replay::run(args),
        Command::Study(args) => study::run(*args),
        Command::TrainRl(args) => train_rl::run(args),
        #[cfg(feature = "ros")]
        Command::Topic(args) => topic::run(args),
    }
}
