//! Why a lane graph was refused: each error names the lanelet (and the bound or reference)
//! at fault, so that a user can find it in the map file.

use super::id::LaneletId;
use thiserror::Error;

/// A lane graph that cannot be built.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum MapError {
    #[error("the map has no lanelets")]
    Empty,
    #[error("the map has {count} lanelets, more than the {limit} a lane graph holds")]
    TooManyLanelets { count: usize, limit: usize },
    #[error("the map has {count} boundary points, more than the {limit} a lane graph holds")]
    TooManyPoints { count: usize, limit: usize },
    #[error("lanelet {0} is defined twice")]
    DuplicateId(LaneletId),
    #[error("lanelet {lanelet}: its {bound} bound has {points} point(s); at least 2 are needed")]
    TooFewPoints {
        lanelet: LaneletId,
        bound: &'static str,
        points: usize,
    },
    #[error("lanelet {lanelet}: point {index} of its {bound} bound is not finite ({x}, {y})")]
    NotFinite {
        lanelet: LaneletId,
        bound: &'static str,
        index: usize,
        x: f64,
        y: f64,
    },
    #[error("lanelet {lanelet}: its {bound} bound has zero length")]
    ZeroLength {
        lanelet: LaneletId,
        bound: &'static str,
    },
    #[error("lanelet {lanelet}: its {field} names lanelet {target}, which the map does not hold")]
    DanglingReference {
        lanelet: LaneletId,
        field: &'static str,
        target: LaneletId,
    },
    #[error("lanelet {lanelet}: speed limit {value} m/s is not finite and > 0")]
    BadSpeedLimit { lanelet: LaneletId, value: f64 },
    #[error("lanelet {lanelet}: {reason}")]
    BadLanelet { lanelet: LaneletId, reason: String },
}
