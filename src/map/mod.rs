//! Road maps as lane graphs: lanelets (left and right boundary polylines, a centreline, the
//! width along it), their predecessors and successors, left and right neighbours, speed limits
//! and stop lines; a spatial index for matching a vehicle to the lanelet it drives on; and the
//! readers of the map formats users have (CommonRoad XML, Lanelet2 OSM).
//!
//! Pure like the rest of the library: readers take the file's text, never a path, and refuse
//! what they cannot read with a typed error naming the element (and the line) at fault.

mod error;
mod graph;
mod id;
pub mod lanelet2;
mod polyline;
pub mod read;

pub use error::MapError;
pub use graph::{
    LaneGraph, LaneMatch, Lanelet, LaneletId, LaneletSpec, Neighbour, Side, MAX_LANELETS,
    MAX_POINTS,
};
pub use polyline::{Polyline, Projection};
pub use read::ReadError;
