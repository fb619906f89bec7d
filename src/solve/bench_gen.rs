//! Random driving situations of the paper's two kinds, shared by `pgame bench` and the tests.
//!
//! * Highway traffic (the lane-change game): `n` vehicles placed uniformly at random over 3
//!   lanes of 5 m and `n x 10 m` of straight road (about one vehicle per 30 m of lane, whatever
//!   `n`), speeds and desired speeds uniform in 20-30 m/s, 21 actions each, tanh box pair cost,
//!   weights (1, 1, 4). Vehicles in the same lane start at least `min_gap` apart so no situation
//!   begins in a collision.
//! * Intersection: `n` vehicles on random routes (approach and turn) of a 4-way intersection,
//!   before the box, with the inverse-distance pair cost gated by route conflicts and either the
//!   continuous acceleration box [-3, 3] or the paper's seven accelerations.
//!
//! Every situation is a pure function of `(seed, sample)`.

use crate::error::{GameError, GeometryError};
use crate::game::{
    ActionSpace, AgentId, AgentSpec, BoxDims, Environment, Game, GameConfig, InverseDistance,
    Kinematics, PairTerm, TanhBox, Weights, PAPER_ACCELERATIONS,
};
use crate::road::{Highway, Intersection};
use crate::vehicle::VehicleState;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::sync::Arc;
use thiserror::Error;

/// Why a situation could not be generated.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum GenError {
    #[error(transparent)]
    Game(#[from] GameError),
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error("cannot place {vehicles} vehicles: {reason}")]
    Placement { vehicles: usize, reason: String },
}

/// Parameters of random highway traffic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HighwayTraffic {
    pub vehicles: usize,
    pub lanes: usize,
    /// Lane width, m.
    pub lane_width: f64,
    /// Road length per vehicle over which vehicles are placed, m (10 in the study).
    pub road_per_vehicle: f64,
    /// Initial speed range, m/s.
    pub speed: (f64, f64),
    /// Desired speed range, m/s.
    pub desired_speed: (f64, f64),
    /// Minimum initial distance between vehicles in the same lane, m (between centres; with
    /// trucks, between footprints).
    pub min_gap: f64,
    /// Fraction of vehicles that are trucks (12 m x 2.5 m; 0 in the paper's traffic, where
    /// every vehicle is a 4.5 m x 2 m car and no random number is drawn for it).
    pub truck_share: f64,
    /// The highway pair term (the paper's by default).
    pub tanh_box: TanhBox,
}

/// Footprint of the trucks of [`HighwayTraffic::truck_share`].
pub const TRUCK: BoxDims = BoxDims {
    length: 12.0,
    width: 2.5,
};

impl HighwayTraffic {
    /// The density: `n` vehicles over 3 lanes and `n x 10` m.
    pub fn new(vehicles: usize) -> Self {
        Self {
            vehicles,
            lanes: 3,
            lane_width: 5.0,
            road_per_vehicle: 10.0,
            speed: (20.0, 30.0),
            desired_speed: (20.0, 30.0),
            min_gap: 8.0,
            truck_share: 0.0,
            tanh_box: TanhBox::default(),
        }
    }

    /// Situation `sample` of the stream `seed`, with the game configuration `config`.
    pub fn game(&self, seed: u64, sample: u64, config: GameConfig) -> Result<Game, GenError> {
        let mut rng = rng_for(seed, sample);
        let n = self.vehicles;
        let span = self.road_per_vehicle * n as f64;
        let road = Highway::straight(self.lanes, self.lane_width, span + 600.0)?;
        let mut placed: Vec<(f64, usize, BoxDims)> = Vec::with_capacity(n);
        let mut tries = 0;
        while placed.len() < n {
            tries += 1;
            if tries > 10_000 * n.max(1) {
                return Err(GenError::Placement {
                    vehicles: n,
                    reason: format!("no room at {} m per vehicle", self.road_per_vehicle),
                });
            }
            let x = 50.0 + rng.gen::<f64>() * span;
            let lane = rng.gen_range(0..self.lanes);
            let dims = if self.truck_share > 0.0 && rng.gen::<f64>() < self.truck_share {
                TRUCK
            } else {
                BoxDims::default()
            };
            // Centre distance for cars alike (the paper's traffic); footprints otherwise.
            let clear = |d2: &BoxDims| {
                if self.truck_share > 0.0 {
                    self.min_gap + 0.5 * (dims.length + d2.length)
                } else {
                    self.min_gap
                }
            };
            if placed
                .iter()
                .all(|(x2, l2, d2)| *l2 != lane || (x - x2).abs() >= clear(d2))
            {
                placed.push((x, lane, dims));
            }
        }
        let agents = placed
            .iter()
            .enumerate()
            .map(|(k, &(x, lane, dims))| AgentSpec {
                id: AgentId(k as u32 + 1),
                kinematics: Kinematics::Highway(VehicleState {
                    x,
                    y: self.lane_width * (lane as f64 + 0.5),
                    v: rng.gen_range(self.speed.0..=self.speed.1),
                    phi: 0.0,
                    beta: 0.0,
                }),
                desired_speed: rng.gen_range(self.desired_speed.0..=self.desired_speed.1),
                weights: Weights::default(),
                actions: ActionSpace::lane_change(),
                pair_term: PairTerm::TanhBox(self.tanh_box),
                dims,
            })
            .collect();
        Ok(Game::new(
            Environment::Highway(Arc::new(road)),
            agents,
            config,
        )?)
    }
}

/// Parameters of random intersection situations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntersectionTraffic {
    pub vehicles: usize,
    /// Continuous acceleration box `[-3, 3]` (else the paper's seven accelerations).
    pub continuous: bool,
    /// Initial speed range, m/s.
    pub speed: (f64, f64),
    /// Desired speed range, m/s.
    pub desired_speed: (f64, f64),
    /// Minimum initial distance between vehicles on the same approach, m.
    pub min_gap: f64,
}

impl IntersectionTraffic {
    /// Five vehicles with continuous accelerations (the paper's intersection study).
    pub fn new(vehicles: usize) -> Self {
        Self {
            vehicles,
            continuous: true,
            speed: (5.0, 12.0),
            desired_speed: (8.0, 14.0),
            min_gap: 10.0,
        }
    }

    pub fn game(&self, seed: u64, sample: u64, config: GameConfig) -> Result<Game, GenError> {
        let mut rng = rng_for(seed, sample);
        let ix = Arc::new(Intersection::new((0.0, 0.0), 5.0, 40.0, 40.0, 2.5)?);
        let n = self.vehicles;
        let room = ix.approach_length() - 5.0;
        let mut placed: Vec<(usize, usize, f64)> = Vec::with_capacity(n);
        let mut tries = 0;
        while placed.len() < n {
            tries += 1;
            if tries > 10_000 * n.max(1) {
                return Err(GenError::Placement {
                    vehicles: n,
                    reason: format!("the four approaches hold fewer than {n} vehicles"),
                });
            }
            let ap = rng.gen_range(0..4);
            let turn = rng.gen_range(0..3);
            let s = rng.gen::<f64>() * room;
            if placed
                .iter()
                .all(|&(a2, _, s2)| a2 != ap || (s - s2).abs() >= self.min_gap)
            {
                placed.push((ap, turn, s));
            }
        }
        let actions = if self.continuous {
            ActionSpace::paper_interval()
        } else {
            ActionSpace::accelerations(&PAPER_ACCELERATIONS)
        };
        let agents = placed
            .iter()
            .enumerate()
            .map(|(k, &(ap, turn, s))| AgentSpec {
                id: AgentId(k as u32 + 1),
                kinematics: Kinematics::Route {
                    route: ix.routes()[ap * 3 + turn].clone(),
                    s,
                    v: rng.gen_range(self.speed.0..=self.speed.1),
                },
                desired_speed: rng.gen_range(self.desired_speed.0..=self.desired_speed.1),
                weights: Weights::default(),
                actions: actions.clone(),
                pair_term: PairTerm::InverseDistance(InverseDistance::default()),
                dims: BoxDims::default(),
            })
            .collect();
        Ok(Game::new(Environment::Intersection(ix), agents, config)?)
    }
}

fn rng_for(seed: u64, sample: u64) -> StdRng {
    StdRng::seed_from_u64(
        seed.wrapping_mul(0x9E37_79B9_7F4A_7C15)
            ^ sample.wrapping_add(1).wrapping_mul(0xD1B5_4A32_D192_ED03),
    )
}
