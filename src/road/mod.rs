//! Road and route geometry: multi-lane highways (straight and constant-curvature
//! segments) and a 4-way intersection whose vehicles follow fixed routes as 1-D paths.

pub mod footprint;
pub mod geometry;
mod highway;
mod intersection;
mod path;

pub use footprint::{BoxDims, OrientedBox};
pub use highway::{FrenetPose, Highway, LaneExtent, Segment};
pub use intersection::{
    Approach, ConflictZone, Intersection, RightOfWay, Route, RouteSpec, Turn, WAITING,
};
pub use path::{Path, PathPose, Piece, ProjectionHint};
