//! Road maps as lane graphs: lanelets (left and right boundary polylines, a centreline, the
//! width along it), their predecessors and successors, left and right neighbours, speed limits
//! and stop lines; a spatial index for matching a vehicle to the lanelet it drives on; and the
//! readers of the map formats users have (CommonRoad XML, Lanelet2 OSM, OpenDRIVE); and the
//! corridor that gives a route of the graph to the planner as its multi-lane road; and the
//! conflict areas where lanelets of different routes meet, with who gives way there.
//!
//! Pure like the rest of the library: readers take the file's text, never a path, and refuse
//! what they cannot read with a typed error naming the element (and the line) at fault.

pub mod commonroad;
pub mod conflict;
mod corridor;
mod error;
mod formats;
mod graph;
mod id;
pub mod junction;
pub mod lanelet2;
pub mod opendrive;
mod polyline;
pub mod read;

pub use corridor::{Corridor, CorridorError};
pub use error::MapError;
pub use formats::{parse_by_extension, parse_with_controls, MapFileError};
pub use graph::{
    LaneGraph, LaneMatch, Lanelet, LaneletId, LaneletSpec, Neighbour, Side, MAX_LANELETS,
    MAX_POINTS,
};
pub use polyline::{Polyline, Projection};
pub use read::ReadError;
