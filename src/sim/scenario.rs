//! Scenario files (`params/scenarios/*.yaml`): road, vehicles, behaviours and every parameter of
//! the paper as a named field with the paper's value as default. Unknown fields are refused;
//! [`Scenario::parse`] validates everything and names the offending field.
//!
//! Lanes are numbered as in the paper: `lane: 1` is the rightmost lane.

use super::behaviour::{Behaviour, IdmParams, ScriptedAction};
use super::replay::{Frame, ReplayError, Trajectory};
pub use super::replay::{ReplaySample, ReplaySpec};
use super::world::{Motion, SimVehicle, World, WorldConfig};
use super::SimError;
use crate::drivers::IdmMobilParams;
use crate::error::GeometryError;
use crate::game::{Action, AgentId, Environment, GameConfig, InverseDistance, TanhBox, Weights};
use crate::planner::{ActionConfig, ActionKind, PlannerConfig};
use crate::road::BoxDims;
use crate::road::{Highway, Intersection, LaneExtent, Segment};
use crate::solve::Solver;
use crate::vehicle::{LaneDriver, VehicleState};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use thiserror::Error;

/// Why a scenario file was refused.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// Syntax error, unknown field, wrong type (the message carries the location).
    #[error("scenario file: {0}")]
    Parse(String),
    #[error("scenario field '{field}': {reason}")]
    Invalid { field: String, reason: String },
    #[error("scenario field '{field}': unknown route '{name}' (known routes: {known})")]
    UnknownRoute {
        field: String,
        name: String,
        known: String,
    },
    #[error("vehicles {a} and {b} overlap at the start")]
    Overlap { a: u32, b: u32 },
    #[error("scenario road: {0}")]
    Geometry(#[from] GeometryError),
    #[error("cannot read scenario file {path}: {reason}")]
    Io { path: String, reason: String },
    #[error(transparent)]
    Sim(#[from] SimError),
    /// A replayed trajectory was refused (`origin`: its `samples` or its `file`).
    #[error("vehicle {id}: replay {origin}: {source}")]
    Replay {
        id: u32,
        origin: String,
        source: ReplayError,
    },
}

/// Which equilibrium seeker the `ne` behaviours use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SolverKind {
    /// Potential function optimisation (Algorithm 2 / continuous PFO).
    #[default]
    Pfo,
    /// Best-response dynamics.
    Brd,
}

impl SolverKind {
    pub fn name(self) -> &'static str {
        match self {
            SolverKind::Pfo => "pfo",
            SolverKind::Brd => "brd",
        }
    }
}

/// The solver for `kind` on games with `actions`.
///
/// Potential optimisation runs without a wall-clock budget, so that a decision never depends
/// on how fast the machine is: the simulator stays deterministic (proven optimum every time).
pub fn make_solver(kind: SolverKind, actions: ActionKind) -> Arc<dyn Solver> {
    use crate::solve::{brd::BestResponse, continuous::ContinuousPfo, exact::ExactPfo};
    let exact = ExactPfo {
        time_budget: None,
        ..ExactPfo::default()
    };
    match (kind, actions) {
        (SolverKind::Pfo, ActionKind::Finite) => Arc::new(exact),
        (SolverKind::Pfo, ActionKind::Continuous) => Arc::new(ContinuousPfo {
            exact,
            ..ContinuousPfo::default()
        }),
        (SolverKind::Brd, _) => Arc::new(BestResponse::default()),
    }
}

/// Road of a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum RoadSpec {
    Highway(HighwaySpec),
    Intersection(IntersectionSpec),
}

/// A multi-lane highway (paper: 3 lanes of 5 m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HighwaySpec {
    pub lanes: usize,
    /// m (paper: 5)
    pub lane_width: f64,
    /// Stretches of the right road edge (length m, curvature 1/m).
    pub segments: Vec<Segment>,
    /// Where the right edge starts, in map coordinates (default: the origin, heading +x). A
    /// map's route ([`crate::map::Corridor`]) starts wherever the map puts it.
    #[serde(skip_serializing_if = "RoadOrigin::is_zero")]
    pub origin: RoadOrigin,
    /// The road as the carriageway of a map's route instead: [`Scenario::parse_in`] reads
    /// the map and sets `lanes`, `lane_width`, `segments` and `origin` from the route's
    /// corridor (which the file must then leave out).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub map: Option<MapRoadSpec>,
    /// Lanes that exist only over some stations (a map's on-ramp or lane drop); every other
    /// lane runs the whole road.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub lane_extents: Vec<LaneExtent>,
}

/// A highway taken from a map: the carriageway of the shortest route between two points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapRoadSpec {
    /// The map file (`.xml` CommonRoad, `.osm` Lanelet2, `.xodr` OpenDRIVE), relative to the
    /// scenario file.
    pub file: String,
    /// Points (x, y) in map coordinates on the route's first and last lanelets.
    pub start: [f64; 2],
    pub goal: [f64; 2],
}

/// Start of a highway's right edge: position, m, and heading, rad (counter-clockwise from +x).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoadOrigin {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
}

impl RoadOrigin {
    fn is_zero(&self) -> bool {
        *self == Self::default()
    }
}

impl HighwaySpec {
    /// The highway a map's corridor gives (its lanes, lane width, reference line and origin).
    pub fn from_corridor(corridor: &crate::map::Corridor) -> Self {
        Self {
            lanes: corridor.lanes,
            lane_width: corridor.lane_width,
            segments: corridor.segments.clone(),
            origin: RoadOrigin {
                x: corridor.origin.0,
                y: corridor.origin.1,
                heading: corridor.origin.2,
            },
            map: None,
            lane_extents: corridor.lane_extents.clone(),
        }
    }
}

impl Default for HighwaySpec {
    fn default() -> Self {
        Self {
            lanes: 3,
            lane_width: 5.0,
            segments: vec![Segment {
                length: 3000.0,
                curvature: 0.0,
            }],
            origin: RoadOrigin::default(),
            map: None,
            lane_extents: Vec::new(),
        }
    }
}

/// A 4-way intersection with one lane per direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntersectionSpec {
    /// m
    pub lane_width: f64,
    /// Length of each approach before the box, m.
    pub approach_length: f64,
    /// Length of each exit after the box, m.
    pub exit_length: f64,
    /// Centre-line distance below which two routes conflict, m.
    pub conflict_distance: f64,
    /// The intersection as a junction of a map instead: [`Scenario::parse_in`] reads the map
    /// and lays its routes out ([`crate::map::junction`]) with `approach_length`,
    /// `exit_length` and `conflict_distance`; the lane width is the map's (leave it out).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub map: Option<JunctionMapSpec>,
    /// The junction the map gave ([`Scenario::read_map_file`]); not written to files.
    #[serde(skip)]
    pub resolved: Option<Arc<Intersection>>,
}

impl Default for IntersectionSpec {
    fn default() -> Self {
        Self {
            lane_width: 4.0,
            approach_length: 40.0,
            exit_length: 40.0,
            conflict_distance: 3.0,
            map: None,
            resolved: None,
        }
    }
}

/// An intersection taken from a map: one of its junctions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JunctionMapSpec {
    /// The map file (`.xml` CommonRoad, `.osm` Lanelet2, `.xodr` OpenDRIVE), relative to the
    /// scenario file.
    pub file: String,
    /// Which junction (0: the one with the most lanelets, [`crate::map::junction::junction`]).
    #[serde(default)]
    pub junction: usize,
    /// How the vehicles' `route`s name the junction's routes.
    #[serde(default)]
    pub route_names: RouteNames,
}

/// Names of a map junction's routes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RouteNames {
    /// By lanelet ids, `approach-junction...-exit` (`31-42-23`).
    #[default]
    Lanelets,
    /// By side and turn as on the paper's intersection (`south_straight`, `east_left`;
    /// [`crate::map::junction::compass_names`]): a scenario written for it runs on the map.
    Compass,
}

/// The map file a scenario names, relative to `base` (else to the working directory), read.
fn read_named_map(
    file: &str,
    base: Option<&std::path::Path>,
) -> Result<(std::path::PathBuf, String), ScenarioError> {
    let path = match base {
        Some(b) => b.join(file),
        None => std::path::PathBuf::from(file),
    };
    let text = std::fs::read_to_string(&path).map_err(|e| ScenarioError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    })?;
    Ok((path, text))
}

/// With `road: intersection: map:`, reads the map and makes its junction the scenario's
/// intersection (its rules from the map's conflict areas), its routes named as asked.
fn read_junction_map(
    x: &mut IntersectionSpec,
    base: Option<&std::path::Path>,
) -> Result<(), ScenarioError> {
    let Some(spec) = x.map.clone() else {
        return Ok(());
    };
    let invalid = |reason: String| ScenarioError::Invalid {
        field: "road.intersection.map".into(),
        reason,
    };
    if x.lane_width != IntersectionSpec::default().lane_width {
        return Err(invalid(
            "an intersection from a map takes its lane width from the map: leave lane_width out"
                .into(),
        ));
    }
    let (path, text) = read_named_map(&spec.file, base)?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    let (graph, controls) = crate::map::parse_with_controls(ext, &text)
        .map_err(|e| invalid(format!("{}: {e}", path.display())))?;
    let areas = crate::map::conflict::conflict_areas(&graph, &controls)
        .map_err(|e| invalid(format!("{}: {e}", path.display())))?;
    let params = crate::map::junction::JunctionParams {
        approach_length: x.approach_length,
        exit_length: x.exit_length,
        conflict_distance: x.conflict_distance,
    };
    let j = crate::map::junction::junction(&graph, &areas, spec.junction, &params)
        .map_err(|e| invalid(format!("{}: {e}", path.display())))?;
    let mut ix = j.intersection;
    if spec.route_names == RouteNames::Compass {
        let names = crate::map::junction::compass_names(&ix)
            .map_err(|e| invalid(format!("{}: {e}", path.display())))?;
        ix = ix
            .with_route_names(&names)
            .map_err(|e| invalid(format!("{}: {e}", path.display())))?;
    }
    // The scenario keeps the map's full path, as a highway's does.
    let file = std::fs::canonicalize(&path)
        .map(|p| p.display().to_string())
        .unwrap_or(spec.file.clone());
    x.map = Some(JunctionMapSpec { file, ..spec });
    x.resolved = Some(Arc::new(ix));
    Ok(())
}

/// Behaviour of a vehicle in a scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum BehaviourSpec {
    #[default]
    Ne,
    ConstantSpeed,
    RandomAcceleration,
    Idm,
    /// Highway IDM with MOBIL lane changes: the scenario's `idm_mobil` parameters, or the
    /// vehicle's own `idm_mobil` (e.g. a truck's).
    IdmMobil,
    Scripted(Vec<ScriptedAction>),
    /// Commanded from outside ([`World::set_external_command`]), e.g. by the ROS planner.
    External,
    /// Follows a given trajectory and reacts to nothing (recorded traffic,
    /// [`super::replay`]): `replay: {samples: [{t, s, d, v}, ...]}` or `replay: {file: CSV}`.
    /// The vehicle's `s`, `speed` and `lane` must be where the trajectory is at t = 0.
    Replay(ReplaySpec),
}

/// One vehicle of a scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    pub id: u32,
    /// Highway lane, 1 = rightmost.
    #[serde(default)]
    pub lane: Option<i64>,
    /// Intersection route name (`south_straight`, `east_left`, ...).
    #[serde(default)]
    pub route: Option<String>,
    /// Station along the road (highway, m, of the right edge) or the route (m from its start).
    pub s: f64,
    /// Initial speed, m/s.
    pub speed: f64,
    /// Desired speed `v_d`, m/s (> 0).
    pub desired_speed: f64,
    /// Cost weights; default: the scenario's `weights`.
    #[serde(default)]
    pub weights: Option<Weights>,
    #[serde(default)]
    pub behaviour: BehaviourSpec,
    /// Footprint; defaults to the scenario's `vehicle_size`.
    #[serde(default)]
    pub size: Option<BoxDims>,
    /// Speed-tracking weight this vehicle's `ne` planner assumes for every other vehicle
    /// (absent: their true weights). A larger value models the others as less willing to
    /// yield: the vehicle still plays an exact potential game, but a more cautious one, which
    /// keeps it safe among traffic that does not play the equilibrium (docs/safety-envelope.md).
    #[serde(default)]
    pub assumed_others_speed_weight: Option<f64>,
    /// Safety envelope this vehicle's `ne` planner applies to its own strategy set (absent:
    /// the paper's method, unrestricted).
    #[serde(default)]
    pub envelope: Option<crate::planner::envelope::EnvelopeParams>,
    /// An `ne` vehicle that tracks the others and learns what kind of driver each is
    /// (player, follower, constant speed) and its desired speed, holding those it believes not
    /// to play to their predictions ([`crate::planner::intentions`]). Default: no (the paper).
    #[serde(default)]
    pub intentions: bool,
    /// IDM/MOBIL parameters of this vehicle when its behaviour is `idm_mobil` (absent: the
    /// scenario's `idm_mobil`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub idm_mobil: Option<IdmMobilParams>,
}

/// A scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// Simulated time, s.
    #[serde(default = "default_duration")]
    pub duration: f64,
    /// Integration step, s (default 0.05).
    #[serde(default = "default_sim_dt")]
    pub sim_dt: f64,
    /// Re-decision period, s (paper: 0.5).
    #[serde(default = "default_decision_period")]
    pub decision_period: f64,
    /// Seed of the random behaviours.
    #[serde(default)]
    pub seed: u64,
    /// Id of the ego vehicle (the paper's vehicle 1).
    #[serde(default = "default_ego")]
    pub ego: u32,
    #[serde(default)]
    pub solver: SolverKind,
    /// Horizon (dt, steps T), bicycle (lf, lr, max_steer), steering laws, off-road penalty
    /// `gamma`, tie-break.
    #[serde(default)]
    pub game: GameConfig,
    /// Highway pair cost: `dxc`, `dyc`, `beta`.
    #[serde(default)]
    pub tanh_box: TanhBox,
    /// Intersection pair cost: `delta`, `clearance`, `body` (footprint the distance is measured
    /// between; null = centres, as the paper).
    #[serde(default)]
    pub inverse_distance: InverseDistance,
    #[serde(default)]
    pub actions: ActionConfig,
    #[serde(default)]
    pub idm: IdmParams,
    /// Default parameters of `idm_mobil` vehicles (a car: Treiber et al. 2000 IDM, Kesting et
    /// al. 2007 MOBIL; see [`crate::sim::traffic`]).
    #[serde(default)]
    pub idm_mobil: IdmMobilParams,
    /// Default cost weights `theta` of every vehicle (paper, lane change: 1, 1, 4).
    #[serde(default)]
    pub weights: Weights,
    /// Default footprint of every vehicle.
    #[serde(default)]
    pub vehicle_size: BoxDims,
    /// Only vehicles within this distance (m) enter a planner's game (null = all).
    #[serde(default)]
    pub planning_range: Option<f64>,
    /// At most this many agents in a planner's game, chosen by relevance (the leaders and
    /// followers in the decider's lane and the lanes next to it first; null = every vehicle
    /// within `planning_range`). The planner node's `max_agents`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_players: Option<usize>,
    /// Ids of vehicles that do not play the game (e.g. an ego under a baseline controller):
    /// the `ne` planners predict them at constant speed instead of as players.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub non_strategic: Vec<u32>,
    pub road: RoadSpec,
    pub vehicles: Vec<VehicleSpec>,
}

fn default_duration() -> f64 {
    20.0
}
fn default_sim_dt() -> f64 {
    0.05
}
fn default_decision_period() -> f64 {
    0.5
}
fn default_ego() -> u32 {
    1
}

fn invalid(field: impl Into<String>, reason: impl Into<String>) -> ScenarioError {
    ScenarioError::Invalid {
        field: field.into(),
        reason: reason.into(),
    }
}

fn positive(field: &str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(field, format!("must be finite and > 0, got {v}")))
    }
}

fn non_negative(field: &str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(invalid(field, format!("must be finite and >= 0, got {v}")))
    }
}

/// Overrides applied when building a world (the CLI's flags).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunOptions {
    pub solver: Option<SolverKind>,
    pub seed: Option<u64>,
}

impl Scenario {
    /// Parses and validates a scenario from YAML text; replay files it names are read
    /// relative to the working directory (the text has no directory of its own).
    pub fn parse(text: &str) -> Result<Self, ScenarioError> {
        Self::parse_in(text, None)
    }

    /// Reads and parses a scenario file; replay files it names are read relative to its
    /// directory, so that a scenario and its recorded traffic move together.
    pub fn load(path: impl AsRef<std::path::Path>) -> Result<Self, ScenarioError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Io {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::parse_in(&text, path.parent())
    }

    /// [`Scenario::parse`] with replay files relative to `base` (None: the working
    /// directory).
    pub fn parse_in(text: &str, base: Option<&std::path::Path>) -> Result<Self, ScenarioError> {
        let mut sc: Scenario =
            serde_saphyr::from_str(text).map_err(|e| ScenarioError::Parse(e.to_string()))?;
        sc.read_replay_files(base)?;
        sc.read_map_file(base)?;
        sc.validate()?;
        Ok(sc)
    }

    /// Reads the CSV files of the `replay` vehicles (relative to `base`, else to the working
    /// directory): a scenario built in code with [`ReplaySpec::from_file`] calls this before
    /// validating. The only file access of this module besides [`Scenario::load`].
    pub fn read_replay_files(
        &mut self,
        base: Option<&std::path::Path>,
    ) -> Result<(), ScenarioError> {
        for v in &mut self.vehicles {
            if let BehaviourSpec::Replay(spec) = &mut v.behaviour {
                spec.read_file(base)
                    .map_err(|source| ScenarioError::Replay {
                        id: v.id,
                        origin: spec.origin(),
                        source,
                    })?;
            }
        }
        Ok(())
    }

    /// With `road: highway: map:`, reads the map (relative to `base`, else to the working
    /// directory) and sets the highway from its route's corridor. The map's road must follow
    /// the route to its goal: a route the corridor cuts short is refused.
    pub fn read_map_file(&mut self, base: Option<&std::path::Path>) -> Result<(), ScenarioError> {
        let h = match &mut self.road {
            RoadSpec::Highway(h) => h,
            RoadSpec::Intersection(x) => return read_junction_map(x, base),
        };
        let Some(spec) = h.map.clone() else {
            return Ok(());
        };
        let invalid = |reason: String| ScenarioError::Invalid {
            field: "road.highway.map".into(),
            reason,
        };
        let drawn = HighwaySpec {
            map: None,
            ..h.clone()
        };
        let (path, text) = read_named_map(&spec.file, base)?;
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        let graph = crate::map::parse_by_extension(ext, &text)
            .map_err(|e| invalid(format!("{}: {e}", path.display())))?;
        let at = |p: [f64; 2], what: &str| {
            graph
                .locate(crate::road::geometry::Point2::new(p[0], p[1]), None, 1.0)
                .map(|m| m.lanelet)
                .ok_or_else(|| invalid(format!("the {what} {p:?} lies on no lanelet of the map")))
        };
        let (from, to) = (at(spec.start, "start")?, at(spec.goal, "goal")?);
        let route = graph
            .shortest_route(from, to, 50.0)
            .ok_or_else(|| invalid(format!("lanelet {to} cannot be reached from {from}")))?;
        let corridor = crate::map::Corridor::along(&graph, &route)
            .map_err(|e| invalid(format!("{}: {e}", path.display())))?;
        if let Some(cut) = corridor.truncated_at {
            return Err(invalid(format!(
                "the map's carriageway does not follow the route past lanelet {cut}"
            )));
        }
        let resolved = HighwaySpec::from_corridor(&corridor);
        // The scenario a run writes (`scenario.yaml`) holds both the map and what it gave.
        if drawn != HighwaySpec::default() && drawn != resolved {
            return Err(invalid(
                "a highway from a map takes its lanes, lane width, segments and origin from the map: leave them out"
                    .into(),
            ));
        }
        // The scenario keeps the map's full path: the `scenario.yaml` a run writes elsewhere
        // still names it.
        let file = std::fs::canonicalize(&path)
            .map(|p| p.display().to_string())
            .unwrap_or(spec.file);
        *h = HighwaySpec {
            map: Some(MapRoadSpec { file, ..spec }),
            ..resolved
        };
        Ok(())
    }

    /// The road as a game environment.
    pub fn environment(&self) -> Result<Environment, ScenarioError> {
        Ok(match &self.road {
            RoadSpec::Highway(h) => Environment::Highway(Arc::new(
                Highway::new(
                    h.lanes,
                    h.lane_width,
                    (h.origin.x, h.origin.y, h.origin.heading),
                    &h.segments,
                )?
                .with_lane_extents(&h.lane_extents)?,
            )),
            RoadSpec::Intersection(IntersectionSpec {
                resolved: Some(ix), ..
            }) => Environment::Intersection(ix.clone()),
            RoadSpec::Intersection(IntersectionSpec { map: Some(m), .. }) => {
                return Err(ScenarioError::Invalid {
                    field: "road.intersection.map".into(),
                    reason: format!(
                        "the map {} has not been read (load the scenario with Scenario::load or parse_in)",
                        m.file
                    ),
                })
            }
            RoadSpec::Intersection(x) => Environment::Intersection(Arc::new(Intersection::new(
                (0.0, 0.0),
                x.lane_width,
                x.approach_length,
                x.exit_length,
                x.conflict_distance,
            )?)),
        })
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        positive("duration", self.duration)?;
        positive("sim_dt", self.sim_dt)?;
        positive("decision_period", self.decision_period)?;
        let ratio = self.decision_period / self.sim_dt;
        if (ratio - ratio.round()).abs() > 1e-6 || ratio.round() < 1.0 {
            return Err(invalid(
                "decision_period",
                format!(
                    "must be a whole multiple of sim_dt ({} s), got {} s",
                    self.sim_dt, self.decision_period
                ),
            ));
        }
        let g = &self.game;
        positive("game.horizon.dt", g.horizon.dt)?;
        if g.horizon.steps == 0 {
            return Err(invalid("game.horizon.steps", "must be >= 1"));
        }
        if g.horizon.substeps == 0 {
            return Err(invalid("game.horizon.substeps", "must be >= 1"));
        }
        positive("game.bicycle.lf", g.bicycle.lf)?;
        positive("game.bicycle.lr", g.bicycle.lr)?;
        positive("game.bicycle.max_steer", g.bicycle.max_steer)?;
        non_negative(
            "game.steering.lane_change_steer",
            g.steering.lane_change_steer,
        )?;
        non_negative("game.steering.centring_gain", g.steering.centring_gain)?;
        positive(
            "game.steering.arrive_tolerance",
            g.steering.arrive_tolerance,
        )?;
        non_negative("game.off_road_penalty", g.off_road_penalty)?;
        non_negative("game.tie_break", g.tie_break)?;
        positive("tanh_box.dxc", self.tanh_box.dxc)?;
        positive("tanh_box.dyc", self.tanh_box.dyc)?;
        positive("tanh_box.beta", self.tanh_box.beta)?;
        positive("inverse_distance.delta", self.inverse_distance.delta)?;
        non_negative(
            "inverse_distance.clearance",
            self.inverse_distance.clearance,
        )?;
        if let Some(b) = self.inverse_distance.body {
            positive("inverse_distance.body.length", b.length)?;
            positive("inverse_distance.body.width", b.width)?;
        }
        let a = &self.actions;
        if a.kind == ActionKind::Finite && a.accelerations.is_empty() {
            return Err(invalid("actions.accelerations", "must not be empty"));
        }
        for (k, &x) in a.accelerations.iter().enumerate() {
            if !x.is_finite() {
                return Err(invalid(
                    format!("actions.accelerations[{k}]"),
                    format!("must be finite, got {x}"),
                ));
            }
        }
        if !(a.accel_min.is_finite() && a.accel_max.is_finite() && a.accel_min <= a.accel_max) {
            return Err(invalid(
                "actions.accel_min",
                format!(
                    "[accel_min, accel_max] = [{}, {}] is not an interval",
                    a.accel_min, a.accel_max
                ),
            ));
        }
        let p = &self.idm;
        for (f, v) in [
            ("idm.max_accel", p.max_accel),
            ("idm.comfort_decel", p.comfort_decel),
            ("idm.time_headway", p.time_headway),
            ("idm.exponent", p.exponent),
            ("idm.max_brake", p.max_brake),
        ] {
            positive(f, v)?;
        }
        for (f, v) in [
            ("idm.min_gap", p.min_gap),
            ("idm.threat_distance", p.threat_distance),
            ("idm.yield_brake", p.yield_brake),
            ("idm.yield_accel", p.yield_accel),
        ] {
            non_negative(f, v)?;
        }
        if let Some((name, reason)) = self.idm_mobil.invalid_field() {
            return Err(invalid(format!("idm_mobil.{name}"), reason));
        }
        positive("vehicle_size.length", self.vehicle_size.length)?;
        positive("vehicle_size.width", self.vehicle_size.width)?;
        if let Some(r) = self.planning_range {
            positive("planning_range", r)?;
        }
        if self.max_players == Some(0) {
            return Err(ScenarioError::Invalid {
                field: "max_players".into(),
                reason: "must be at least 1 (the deciding vehicle)".into(),
            });
        }
        if let Some(id) = self
            .non_strategic
            .iter()
            .find(|id| !self.vehicles.iter().any(|v| v.id == **id))
        {
            return Err(invalid("non_strategic", format!("no vehicle has id {id}")));
        }
        match &self.road {
            RoadSpec::Highway(h) => {
                if h.lanes == 0 {
                    return Err(invalid("road.highway.lanes", "must be >= 1"));
                }
                positive("road.highway.lane_width", h.lane_width)?;
                if h.segments.is_empty() {
                    return Err(invalid("road.highway.segments", "must not be empty"));
                }
                for (k, s) in h.segments.iter().enumerate() {
                    positive(&format!("road.highway.segments[{k}].length"), s.length)?;
                    if !s.curvature.is_finite() {
                        return Err(invalid(
                            format!("road.highway.segments[{k}].curvature"),
                            "must be finite",
                        ));
                    }
                }
            }
            RoadSpec::Intersection(x) => {
                positive("road.intersection.lane_width", x.lane_width)?;
                positive("road.intersection.approach_length", x.approach_length)?;
                positive("road.intersection.exit_length", x.exit_length)?;
                positive("road.intersection.conflict_distance", x.conflict_distance)?;
            }
        }
        let env = self.environment()?;
        if self.vehicles.is_empty() {
            return Err(invalid("vehicles", "at least one vehicle is needed"));
        }
        for (k, v) in self.vehicles.iter().enumerate() {
            let f = |name: &str| format!("vehicles[{k}] (id {}).{name}", v.id);
            if self.vehicles[..k].iter().any(|o| o.id == v.id) {
                return Err(invalid(f("id"), "appears more than once"));
            }
            if !v.s.is_finite() {
                return Err(invalid(f("s"), format!("must be finite, got {}", v.s)));
            }
            non_negative(&f("speed"), v.speed)?;
            positive(&f("desired_speed"), v.desired_speed)?;
            if let Some(w) = v.assumed_others_speed_weight {
                positive(&f("assumed_others_speed_weight"), w)?;
            }
            if v.intentions && v.behaviour != BehaviourSpec::Ne {
                return Err(invalid(
                    f("intentions"),
                    "only an `ne` vehicle plans with intentions",
                ));
            }
            if let Some((name, reason)) = v.envelope.as_ref().and_then(|e| e.invalid_field()) {
                return Err(invalid(f(&format!("envelope.{name}")), reason));
            }
            if let Some((name, reason)) = v.idm_mobil.as_ref().and_then(|p| p.invalid_field()) {
                return Err(invalid(f(&format!("idm_mobil.{name}")), reason));
            }
            let w = v.weights.unwrap_or(self.weights);
            non_negative(&f("weights.speed"), w.speed)?;
            non_negative(&f("weights.off_road"), w.off_road)?;
            non_negative(&f("weights.pair"), w.pair)?;
            if w.pair != self.weights.pair {
                return Err(invalid(
                    f("weights.pair"),
                    format!(
                        "the pair weight must be common to all vehicles (exact potential game): \
                         {} differs from the scenario's {}",
                        w.pair, self.weights.pair
                    ),
                ));
            }
            if let Some(d) = v.size {
                positive(&f("size.length"), d.length)?;
                positive(&f("size.width"), d.width)?;
            }
            if let BehaviourSpec::Scripted(list) = &v.behaviour {
                for (e, a) in list.iter().enumerate() {
                    if !(a.at.is_finite() && a.accel.is_finite()) {
                        return Err(invalid(
                            f(&format!("behaviour.scripted[{e}]")),
                            "time and acceleration must be finite",
                        ));
                    }
                    if e > 0 && a.at < list[e - 1].at {
                        return Err(invalid(
                            f(&format!("behaviour.scripted[{e}].at")),
                            "entries must be in time order",
                        ));
                    }
                }
            }
            match (&env, v.lane, &v.route) {
                (Environment::Highway(road), Some(lane), None) => {
                    if lane < 1 || lane > road.lanes() as i64 {
                        return Err(invalid(
                            f("lane"),
                            format!(
                                "must be in 1..={} (1 = rightmost), got {lane}",
                                road.lanes()
                            ),
                        ));
                    }
                }
                (Environment::Highway(_), _, _) => {
                    return Err(invalid(
                        f("lane"),
                        "a highway vehicle needs a lane and no route",
                    ))
                }
                (Environment::Intersection(ix), None, Some(name)) => {
                    if ix.route_by_name(name).is_err() {
                        let known: Vec<String> = ix.routes().iter().map(|r| r.name()).collect();
                        return Err(ScenarioError::UnknownRoute {
                            field: f("route"),
                            name: name.clone(),
                            known: known.join(", "),
                        });
                    }
                    if v.s < 0.0 {
                        return Err(invalid(f("s"), "must be >= 0 on a route"));
                    }
                }
                (Environment::Intersection(_), _, _) => {
                    return Err(invalid(
                        f("route"),
                        "an intersection vehicle needs a route and no lane",
                    ))
                }
            }
            if let BehaviourSpec::Replay(spec) = &v.behaviour {
                check_replay_start(v, &replay_track(spec, v, &env)?, &env, f)?;
            }
        }
        if !self.vehicles.iter().any(|v| v.id == self.ego) {
            return Err(invalid(
                "ego",
                format!("no vehicle has id {} (the ego)", self.ego),
            ));
        }
        // Vehicles must not overlap at the start.
        let vehicles = self.sim_vehicles(&env)?;
        for i in 0..vehicles.len() {
            for j in (i + 1)..vehicles.len() {
                if vehicles[i].footprint().overlaps(&vehicles[j].footprint()) {
                    return Err(ScenarioError::Overlap {
                        a: vehicles[i].id.0,
                        b: vehicles[j].id.0,
                    });
                }
            }
        }
        Ok(())
    }

    fn sim_vehicles(&self, env: &Environment) -> Result<Vec<SimVehicle>, ScenarioError> {
        self.vehicles
            .iter()
            .map(|v| {
                let mut motion = match env {
                    Environment::Highway(road) => {
                        let lane = v.lane.unwrap_or(1) - 1;
                        let (x, y, heading) = road.to_global(v.s, road.lane_center(lane));
                        let state = VehicleState {
                            x,
                            y,
                            v: v.speed,
                            phi: heading,
                            beta: 0.0,
                        };
                        Motion::Highway {
                            state,
                            driver: LaneDriver {
                                target_lane: lane,
                                changing: 0,
                                hint: Default::default(),
                            },
                        }
                    }
                    Environment::Intersection(ix) => {
                        let name = v.route.as_deref().unwrap_or_default();
                        Motion::Route {
                            route: ix.route_by_name(name)?,
                            s: v.s,
                            v: v.speed,
                        }
                    }
                };
                if let BehaviourSpec::Replay(spec) = &v.behaviour {
                    motion.place_on(env, &replay_track(spec, v, env)?, 0.0);
                }
                Ok(SimVehicle {
                    id: AgentId(v.id),
                    motion,
                    desired_speed: v.desired_speed,
                    weights: v.weights.unwrap_or(self.weights),
                    dims: v.size.unwrap_or(self.vehicle_size),
                    action: Action::keep(0.0),
                    external: None,
                    assumed_others_speed_weight: v.assumed_others_speed_weight,
                    envelope: v.envelope,
                })
            })
            .collect()
    }

    /// The planners' settings.
    pub fn planner_config(&self) -> PlannerConfig {
        PlannerConfig {
            game: self.game,
            tanh_box: self.tanh_box,
            inverse_distance: self.inverse_distance,
            actions: self.actions.clone(),
            range: self.planning_range,
            max_players: self.max_players,
            non_strategic: self.non_strategic.iter().map(|&id| AgentId(id)).collect(),
            predicted: Vec::new(),
            envelope: None,
        }
    }

    /// Builds the world (solver and seed possibly overridden).
    pub fn build_world(&self, opts: RunOptions) -> Result<World, ScenarioError> {
        self.build_world_in(self.environment()?, opts)
    }

    /// Like [`Scenario::build_world`] in an already built environment, which must be this
    /// scenario's road (a study builds its intersection, with its conflict zones, once).
    pub fn build_world_in(
        &self,
        env: Environment,
        opts: RunOptions,
    ) -> Result<World, ScenarioError> {
        let vehicles = self.sim_vehicles(&env)?;
        let seed = opts.seed.unwrap_or(self.seed);
        let solver_kind = opts.solver.unwrap_or(self.solver);
        let mut solver: Option<Arc<dyn Solver>> = None;
        let mut behaviours = Vec::with_capacity(vehicles.len());
        for v in &self.vehicles {
            behaviours.push(match &v.behaviour {
                BehaviourSpec::Ne => {
                    let s = match &solver {
                        Some(s) => s.clone(),
                        None => {
                            let s = make_solver(solver_kind, self.actions.kind);
                            solver = Some(s.clone());
                            s
                        }
                    };
                    if v.intentions {
                        Behaviour::NeWithIntentions {
                            solver: s,
                            decider: Box::new(crate::planner::decider::Decider::new(Some(
                                crate::planner::intentions::Intentions::default(),
                            ))),
                        }
                    } else {
                        Behaviour::Ne { solver: s }
                    }
                }
                BehaviourSpec::ConstantSpeed => Behaviour::ConstantSpeed,
                BehaviourSpec::RandomAcceleration => Behaviour::RandomAcceleration {
                    rng: Box::new(rand::rngs::StdRng::seed_from_u64(
                        seed ^ (u64::from(v.id).wrapping_mul(0x9E37_79B9_7F4A_7C15)),
                    )),
                },
                BehaviourSpec::Idm => Behaviour::Idm(self.idm),
                BehaviourSpec::IdmMobil => {
                    Behaviour::IdmMobil(v.idm_mobil.unwrap_or(self.idm_mobil))
                }
                BehaviourSpec::Scripted(list) => Behaviour::Scripted(list.clone()),
                BehaviourSpec::External => Behaviour::External,
                BehaviourSpec::Replay(spec) => Behaviour::Replay(replay_track(spec, v, &env)?),
            });
        }
        let config = WorldConfig {
            sim_dt: self.sim_dt,
            steps_per_decision: (self.decision_period / self.sim_dt).round() as u64,
            planner: self.planner_config(),
        };
        Ok(World::new(
            env,
            config,
            vehicles,
            behaviours,
            AgentId(self.ego),
        )?)
    }
}

/// Tolerance of a replayed vehicle's `s` (m) and `speed` (m/s) against its trajectory at
/// t = 0: the 6 decimals of a `log.csv` pass, a file meant for another vehicle does not.
const REPLAY_START_TOLERANCE: f64 = 1e-3;

/// The validated trajectory of vehicle `v` (whose lane or route is valid) in `env`.
fn replay_track(
    spec: &ReplaySpec,
    v: &VehicleSpec,
    env: &Environment,
) -> Result<Trajectory, ScenarioError> {
    let frame = match env {
        Environment::Highway(road) => Frame::Highway {
            default_d: road.lane_center(v.lane.unwrap_or(1) - 1),
            length: road.length(),
        },
        Environment::Intersection(ix) => Frame::Route {
            length: ix
                .route_by_name(v.route.as_deref().unwrap_or_default())?
                .path
                .length(),
        },
    };
    spec.trajectory(frame)
        .map_err(|source| ScenarioError::Replay {
            id: v.id,
            origin: spec.origin(),
            source,
        })
}

/// A replayed vehicle's `s`, `speed` and `lane` must be where its trajectory starts: fields
/// every vehicle has may not contradict what the world does with it.
fn check_replay_start(
    v: &VehicleSpec,
    track: &Trajectory,
    env: &Environment,
    f: impl Fn(&str) -> String,
) -> Result<(), ScenarioError> {
    let start = track.at(0.0);
    for (name, given, expected, unit) in
        [("s", v.s, start.s, "m"), ("speed", v.speed, start.v, "m/s")]
    {
        if (given - expected).abs() > REPLAY_START_TOLERANCE {
            return Err(invalid(
                f(name),
                format!(
                    "{given} {unit}, but the replayed trajectory is at {expected} {unit} at \
                     t = 0 (a replayed vehicle starts where its trajectory is)"
                ),
            ));
        }
    }
    if let (Environment::Highway(road), Some(lane)) = (env, v.lane) {
        let expected = road.lane_of(start.d) + 1;
        if expected != lane {
            return Err(invalid(
                f("lane"),
                format!(
                    "{lane}, but the replayed trajectory starts in lane {expected} \
                     (d = {} m at t = 0)",
                    start.d
                ),
            ));
        }
    }
    Ok(())
}
