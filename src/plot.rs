//! Figures and animations of simulated episodes: plotters' bitmap backend with an embedded
//! font (DejaVu Sans, rendered by ab_glyph), so text renders without fontconfig or freetype.
//!
//! - highway: `trajectory.png` (road, lanes, every vehicle's path, numbered as in the paper),
//!   `velocity.png`, `controls.png` (ego acceleration and steering);
//! - intersection: `snapshots.png` (positions and speeds at chosen times) and, when the
//!   decisions carry best-response traces, `brd_iterations.png`;
//! - [`animation`]: `animation.gif` of the whole episode.

use crate::game::{AgentId, Environment};
use crate::road::{Highway, Intersection};
use crate::sim::{Episode, VehicleRecord};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Once;

/// Why a figure could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    #[error("drawing {file}: {reason}")]
    Draw { file: String, reason: String },
    #[error("nothing to draw: {0}")]
    Empty(String),
}

const FONT: &str = "sans-serif";
static FONT_ONCE: Once = Once::new();

fn register_font() {
    FONT_ONCE.call_once(|| {
        // The bytes are a valid TrueType font shipped with the crate; registration only fails
        // for unparsable bytes, and then text would be missing, not a crash.
        let _ = plotters::style::register_font(
            FONT,
            FontStyle::Normal,
            include_bytes!("../assets/fonts/DejaVuSans.ttf"),
        );
    });
}

fn de(file: &Path, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        file: file.display().to_string(),
        reason: e.to_string(),
    }
}

/// Colour of the k-th vehicle (the ego, first in the paper's numbering, is red).
fn colour(k: usize) -> RGBColor {
    const P: [RGBColor; 8] = [
        RGBColor(214, 39, 40),
        RGBColor(31, 119, 180),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(23, 190, 207),
    ];
    P[k % P.len()]
}

/// Colour index of each vehicle: the ego first, then the others in log order.
fn order(ep: &Episode) -> Vec<AgentId> {
    let mut ids = ep.ids();
    ids.sort_by_key(|&id| (id != ep.ego, id));
    ids
}

/// Draws the episode's figures into `dir`; returns the files written.
pub fn figures(env: &Environment, ep: &Episode, dir: &Path) -> Result<Vec<PathBuf>, PlotError> {
    register_font();
    if ep.steps.is_empty() {
        return Err(PlotError::Empty("the episode has no steps".into()));
    }
    let mut out = Vec::new();
    match env {
        Environment::Highway(road) => {
            let p = dir.join("trajectory.png");
            trajectory(road, ep, &p)?;
            out.push(p);
            let p = dir.join("velocity.png");
            velocity(ep, &p)?;
            out.push(p);
            let p = dir.join("controls.png");
            controls(ep, &p)?;
            out.push(p);
        }
        Environment::Intersection(ix) => {
            let p = dir.join("snapshots.png");
            snapshots(ix, ep, &p)?;
            out.push(p);
            let p = dir.join("velocity.png");
            velocity(ep, &p)?;
            out.push(p);
            if ep.ego_plans().iter().any(|(_, p)| !p.trace.is_empty()) {
                let p = dir.join("brd_iterations.png");
                brd_iterations(ep, &p)?;
                out.push(p);
            }
        }
    }
    Ok(out)
}

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

/// Road edges (solid) and lane lines (dashed) between stations `s0` and `s1`.
fn road_lines(road: &Highway, s0: f64, s1: f64) -> Vec<(bool, Vec<(f64, f64)>)> {
    let n = 200;
    (0..=road.lanes())
        .map(|k| {
            let d = k as f64 * road.lane_width();
            let pts = (0..=n)
                .map(|i| {
                    let s = s0 + (s1 - s0) * i as f64 / n as f64;
                    let (x, y, _) = road.to_global(s, d);
                    (x, y)
                })
                .collect();
            (k == 0 || k == road.lanes(), pts)
        })
        .collect()
}

fn vehicle_polygon(r: &VehicleRecord, length: f64, width: f64) -> Vec<(f64, f64)> {
    let b = crate::road::OrientedBox {
        x: r.x,
        y: r.y,
        heading: r.heading,
        dims: crate::road::BoxDims { length, width },
    };
    b.corners().to_vec()
}

fn trajectory(road: &Highway, ep: &Episode, file: &Path) -> Result<(), PlotError> {
    let ids = order(ep);
    let tracks: Vec<_> = ids.iter().map(|&id| ep.track(id)).collect();
    let all = || tracks.iter().flatten();
    let (x0, x1) = bounds(all().map(|(_, r)| r.x));
    let (y0, y1) = bounds(all().map(|(_, r)| r.y));
    let (s0, s1) = bounds(all().map(|(_, r)| r.s));
    let straight = road.is_straight_x();
    let (w, h, xr, yr) = if straight {
        let m = 10.0;
        // Headroom above the road for the legend.
        (
            1800u32,
            680u32,
            (x0 - m)..(x1 + m),
            -1.0..(road.width() * 1.6 + 1.0),
        )
    } else {
        // Equal aspect on a curved road.
        let m = 20.0;
        let (lx0, lx1) = (x0.min(x0) - m, x1 + m);
        let (ly0, ly1) = (y0 - m, y1 + m);
        let span_x = lx1 - lx0;
        let span_y = ly1 - ly0;
        let w = 1400u32;
        let h = ((w as f64) * span_y / span_x).clamp(400.0, 1400.0) as u32;
        (w, h, lx0..lx1, ly0..ly1)
    };
    let root = BitMapBackend::new(file, (w, h)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| de(file, x))?;
    let caption = if straight {
        "Vehicle paths (lateral axis stretched; markers every 2 s)"
    } else {
        "Vehicle paths on the curved road (markers every 2 s)"
    };
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, (FONT, 26))
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(xr, yr)
        .map_err(|x| de(file, x))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .label_style((FONT, 18))
        .axis_desc_style((FONT, 20))
        .draw()
        .map_err(|x| de(file, x))?;
    for (edge, pts) in road_lines(road, s0 - 20.0, s1 + 20.0) {
        if edge {
            chart
                .draw_series(LineSeries::new(pts, BLACK.stroke_width(2)))
                .map_err(|x| de(file, x))?;
        } else {
            chart
                .draw_series(DashedLineSeries::new(
                    pts,
                    12,
                    10,
                    RGBColor(120, 120, 120).stroke_width(1),
                ))
                .map_err(|x| de(file, x))?;
        }
    }
    let every = (2.0 / ep.sim_dt).round().max(1.0) as usize;
    for (k, (id, track)) in ids.iter().zip(&tracks).enumerate() {
        let c = colour(k);
        let width = if *id == ep.ego { 3 } else { 2 };
        chart
            .draw_series(LineSeries::new(
                track.iter().map(|(_, r)| (r.x, r.y)),
                c.stroke_width(width),
            ))
            .map_err(|x| de(file, x))?
            .label(if *id == ep.ego {
                format!("vehicle {} (ego)", id.0)
            } else {
                format!("vehicle {}", id.0)
            })
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3)));
        chart
            .draw_series(
                track
                    .iter()
                    .step_by(every)
                    .map(|(_, r)| Circle::new((r.x, r.y), 3, c.filled())),
            )
            .map_err(|x| de(file, x))?;
        if let (Some((_, first)), Some((_, last))) = (track.first(), track.last()) {
            for r in [first, last] {
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        vehicle_polygon(r, 4.5, 2.0),
                        c.mix(0.5).filled(),
                    )))
                    .map_err(|x| de(file, x))?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        id.0.to_string(),
                        (r.x, r.y + if straight { 1.6 } else { 4.0 }),
                        (FONT, 20).into_font().color(&c),
                    )))
                    .map_err(|x| de(file, x))?;
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 16))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|x| de(file, x))?;
    root.present().map_err(|x| de(file, x))?;
    Ok(())
}

fn time_range(ep: &Episode) -> std::ops::Range<f64> {
    let t1 = ep.steps.last().map_or(1.0, |s| s.time).max(ep.sim_dt);
    0.0..t1
}

fn velocity(ep: &Episode, file: &Path) -> Result<(), PlotError> {
    let ids = order(ep);
    let tracks: Vec<_> = ids.iter().map(|&id| ep.track(id)).collect();
    let (v0, v1) = bounds(tracks.iter().flatten().map(|(_, r)| r.v));
    let root = BitMapBackend::new(file, (1100, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| de(file, x))?;
    let mut chart = ChartBuilder::on(&root)
        .caption("Speeds (ego: thick line)", (FONT, 26))
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(time_range(ep), (v0 - 1.0).max(0.0)..(v1 + 1.0))
        .map_err(|x| de(file, x))?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("speed (m/s)")
        .label_style((FONT, 18))
        .axis_desc_style((FONT, 20))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|x| de(file, x))?;
    for (k, (id, track)) in ids.iter().zip(&tracks).enumerate() {
        let c = colour(k);
        let width = if *id == ep.ego { 4 } else { 2 };
        chart
            .draw_series(LineSeries::new(
                track.iter().map(|(t, r)| (*t, r.v)),
                c.stroke_width(width),
            ))
            .map_err(|x| de(file, x))?
            .label(if *id == ep.ego {
                format!("vehicle {} (ego)", id.0)
            } else {
                format!("vehicle {}", id.0)
            })
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 16))
        .position(SeriesLabelPosition::LowerRight)
        .draw()
        .map_err(|x| de(file, x))?;
    root.present().map_err(|x| de(file, x))?;
    Ok(())
}

fn controls(ep: &Episode, file: &Path) -> Result<(), PlotError> {
    let track = ep.track(ep.ego);
    let root = BitMapBackend::new(file, (1100, 750)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| de(file, x))?;
    let (top, bottom) = root.split_vertically(375);
    let panel = |area: &DrawingArea<BitMapBackend, Shift>,
                 title: &str,
                 ydesc: &str,
                 pts: Vec<(f64, f64)>,
                 c: RGBColor|
     -> Result<(), PlotError> {
        let (lo, hi) = bounds(pts.iter().map(|p| p.1));
        let pad = ((hi - lo) * 0.15).max(0.5);
        let mut chart = ChartBuilder::on(area)
            .caption(title, (FONT, 24))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(time_range(ep), (lo - pad)..(hi + pad))
            .map_err(|x| de(file, x))?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(ydesc)
            .label_style((FONT, 17))
            .axis_desc_style((FONT, 19))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|x| de(file, x))?;
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(3)))
            .map_err(|x| de(file, x))?;
        Ok(())
    };
    panel(
        &top,
        &format!("Vehicle {} (ego): acceleration", ep.ego.0),
        "acceleration (m/s²)",
        track.iter().map(|(t, r)| (*t, r.accel)).collect(),
        colour(0),
    )?;
    panel(
        &bottom,
        &format!("Vehicle {} (ego): front steering angle", ep.ego.0),
        "steering (deg)",
        track
            .iter()
            .map(|(t, r)| (*t, r.steer.to_degrees()))
            .collect(),
        colour(1),
    )?;
    root.present().map_err(|x| de(file, x))?;
    Ok(())
}

/// The intersection's roads as filled rectangles (view half-size `r` around the centre).
fn draw_intersection<DB: DrawingBackend>(
    chart: &mut ChartContext<
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    ix: &Intersection,
    r: f64,
) -> Result<(), String> {
    let (cx, cy) = ix.center();
    let w = ix.lane_width();
    let grey = RGBColor(215, 215, 215);
    if ix
        .route(crate::road::Approach::South, crate::road::Turn::Straight)
        .is_none()
    {
        return draw_routes(chart, ix);
    }
    chart
        .draw_series([
            Rectangle::new([(cx - r, cy - w), (cx + r, cy + w)], grey.filled()),
            Rectangle::new([(cx - w, cy - r), (cx + w, cy + r)], grey.filled()),
        ])
        .map_err(|e| e.to_string())?;
    let mid = RGBColor(250, 250, 250);
    for pts in [
        vec![(cx - r, cy), (cx - w, cy)],
        vec![(cx + w, cy), (cx + r, cy)],
        vec![(cx, cy - r), (cx, cy - w)],
        vec![(cx, cy + w), (cx, cy + r)],
    ] {
        chart
            .draw_series(DashedLineSeries::new(pts, 8, 8, mid.stroke_width(2)))
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// A junction of a map: each route's lane as a grey band along its path (the lane width
/// wide), its centre line dashed.
fn draw_routes<DB: DrawingBackend>(
    chart: &mut ChartContext<
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    ix: &Intersection,
) -> Result<(), String> {
    let grey = RGBColor(215, 215, 215);
    let mid = RGBColor(250, 250, 250);
    // Pixels per metre of the chart, for the band's stroke width.
    let (x0, _) = chart.backend_coord(&(0.0, 0.0));
    let (x1, _) = chart.backend_coord(&(1.0, 0.0));
    let px = ((x1 - x0).abs() as f64 * ix.lane_width()).max(1.0) as u32;
    for route in ix.routes() {
        let len = route.path.length();
        let n = (len / 1.0).ceil().max(1.0) as usize;
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                let p = route.path.pose(len * k as f64 / n as f64);
                (p.x, p.y)
            })
            .collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), grey.stroke_width(px)))
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(DashedLineSeries::new(pts, 6, 6, mid.stroke_width(1)))
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Half-size of the intersection views: the approaches' starts are inside.
fn view_radius(ix: &Intersection) -> f64 {
    (ix.approach_length() + ix.lane_width() + 4.0).min(ix.approach_length() + 40.0)
}

/// Times shown in the snapshots: start, the ego's slowest moment (yielding) and 3 s later.
fn snapshot_times(ep: &Episode) -> Vec<f64> {
    let track = ep.track(ep.ego);
    let t_end = track.last().map_or(0.0, |(t, _)| *t);
    let slowest = track
        .iter()
        .min_by(|a, b| a.1.v.total_cmp(&b.1.v))
        .map_or(0.0, |(t, _)| *t);
    let mut ts = vec![0.0, slowest, (slowest + 3.0).min(t_end)];
    ts.dedup_by(|a, b| (*a - *b).abs() < 0.5);
    ts
}

fn snapshots(ix: &Intersection, ep: &Episode, file: &Path) -> Result<(), PlotError> {
    let times = snapshot_times(ep);
    let ids = order(ep);
    let tracks: Vec<_> = ids.iter().map(|&id| ep.track(id)).collect();
    let panel_w = 620u32;
    let root = BitMapBackend::new(file, (panel_w * times.len() as u32, 680)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| de(file, x))?;
    let areas = root.split_evenly((1, times.len()));
    let r = view_radius(ix);
    let (cx, cy) = ix.center();
    for (area, &t) in areas.iter().zip(&times) {
        let mut chart = ChartBuilder::on(area)
            .caption(format!("t = {t:.1} s"), (FONT, 24))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d((cx - r)..(cx + r), (cy - r)..(cy + r))
            .map_err(|x| de(file, x))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 18))
            .draw()
            .map_err(|x| de(file, x))?;
        draw_intersection(&mut chart, ix, r).map_err(|x| de(file, x))?;
        let k_step = ((t / ep.sim_dt).round() as usize).min(ep.steps.len() - 1);
        for (k, (id, track)) in ids.iter().zip(&tracks).enumerate() {
            let c = colour(k);
            // The path driven so far, then the vehicle.
            chart
                .draw_series(LineSeries::new(
                    track.iter().take(k_step + 1).map(|(_, r)| (r.x, r.y)),
                    c.mix(0.6).stroke_width(2),
                ))
                .map_err(|x| de(file, x))?;
            if let Some((_, rec)) = track.get(k_step) {
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        vehicle_polygon(rec, 4.5, 2.0),
                        c.filled(),
                    )))
                    .map_err(|x| de(file, x))?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        id.0.to_string(),
                        (rec.x + 2.0, rec.y + 3.5),
                        (FONT, 20).into_font().color(&BLACK),
                    )))
                    .map_err(|x| de(file, x))?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("v{} = {:.1} m/s", id.0, rec.v),
                        (cx - r + 0.04 * r, cy + r - 0.08 * r - 0.1 * r * k as f64),
                        (FONT, 17).into_font().color(&c),
                    )))
                    .map_err(|x| de(file, x))?;
            }
        }
    }
    root.present().map_err(|x| de(file, x))?;
    Ok(())
}

/// Best-response iterations at two decisions: the ego's slowest moment and 3 s later
/// (as the paper's figure 8c-d): each player's acceleration after every sweep.
fn brd_iterations(ep: &Episode, file: &Path) -> Result<(), PlotError> {
    let plans = ep.ego_plans();
    let times = snapshot_times(ep);
    let pick = |t: f64| {
        plans
            .iter()
            .filter(|(_, p)| !p.trace.is_empty())
            .min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs()))
    };
    let chosen: Vec<_> = times
        .iter()
        .skip(1)
        .filter_map(|&t| pick(t))
        .collect::<Vec<_>>();
    let chosen = if chosen.is_empty() {
        pick(0.0).into_iter().collect()
    } else {
        chosen
    };
    let root =
        BitMapBackend::new(file, (620 * chosen.len().max(1) as u32, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| de(file, x))?;
    let areas = root.split_evenly((1, chosen.len().max(1)));
    let ids = order(ep);
    for (area, (t, plan)) in areas.iter().zip(&chosen) {
        let sweeps = plan.trace.len().saturating_sub(1);
        let mut chart = ChartBuilder::on(area)
            .caption(format!("Best-response sweeps at t = {t:.1} s"), (FONT, 22))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..(sweeps as f64).max(1.0), -3.3..3.3)
            .map_err(|x| de(file, x))?;
        chart
            .configure_mesh()
            .x_desc("best-response sweep (0 = start)")
            .y_desc("acceleration (m/s²)")
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|x| de(file, x))?;
        for (j, pid) in plan.players.iter().enumerate() {
            let k = ids.iter().position(|i| i == pid).unwrap_or(j);
            let c = colour(k);
            // Record 0 is the starting profile, then one record per sweep.
            let pts: Vec<(f64, f64)> = plan
                .trace
                .iter()
                .enumerate()
                .filter_map(|(s, rec)| rec.actions.get(j).map(|a| (s as f64, a.accel)))
                .collect();
            chart
                .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
                .map_err(|x| de(file, x))?
                .label(format!("vehicle {}", pid.0))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3))
                });
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled())))
                .map_err(|x| de(file, x))?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT, 15))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|x| de(file, x))?;
    }
    root.present().map_err(|x| de(file, x))?;
    Ok(())
}

/// Writes an animated GIF of the episode (one frame every 0.2 s of simulated time, played
/// in real time).
pub fn animation(env: &Environment, ep: &Episode, file: &Path) -> Result<(), PlotError> {
    register_font();
    if ep.steps.is_empty() {
        return Err(PlotError::Empty("the episode has no steps".into()));
    }
    let frame_dt = 0.2;
    let every = (frame_dt / ep.sim_dt).round().max(1.0) as usize;
    let ids = order(ep);
    let colour_of = |id: AgentId| colour(ids.iter().position(|i| *i == id).unwrap_or(0));
    let (w, h) = match env {
        Environment::Highway(_) => (1000u32, 360u32),
        Environment::Intersection(_) => (640, 640),
    };
    let root = BitMapBackend::gif(file, (w, h), (frame_dt * 1000.0) as u32)
        .map_err(|x| de(file, x))?
        .into_drawing_area();
    for step in ep.steps.iter().step_by(every) {
        root.fill(&WHITE).map_err(|x| de(file, x))?;
        let ego = step.vehicles.iter().find(|r| r.id == ep.ego);
        match env {
            Environment::Highway(road) => {
                let (ex, ey) = ego.map_or((0.0, 0.0), |r| (r.x, r.y));
                let (x0, x1) = (ex - 50.0, ex + 90.0);
                let half_y = (x1 - x0) * h as f64 / w as f64 / 2.0 * 0.8;
                let (y0, y1) = if road.is_straight_x() {
                    (-3.0, road.width() + 3.0)
                } else {
                    (ey - half_y, ey + half_y)
                };
                let mut chart = ChartBuilder::on(&root)
                    .caption(format!("t = {:.1} s", step.time), (FONT, 22))
                    .margin(10)
                    .x_label_area_size(40)
                    .y_label_area_size(55)
                    .build_cartesian_2d(x0..x1, y0..y1)
                    .map_err(|x| de(file, x))?;
                chart
                    .configure_mesh()
                    .disable_mesh()
                    .x_desc("x (m)")
                    .y_desc("y (m)")
                    .label_style((FONT, 14))
                    .axis_desc_style((FONT, 16))
                    .draw()
                    .map_err(|x| de(file, x))?;
                let s_ego = ego.map_or(0.0, |r| r.s);
                for (edge, pts) in road_lines(road, s_ego - 80.0, s_ego + 120.0) {
                    let pts: Vec<_> = pts
                        .into_iter()
                        .filter(|p| p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1)
                        .collect();
                    if edge {
                        chart
                            .draw_series(LineSeries::new(pts, BLACK.stroke_width(2)))
                            .map_err(|x| de(file, x))?;
                    } else {
                        chart
                            .draw_series(DashedLineSeries::new(
                                pts,
                                10,
                                10,
                                RGBColor(120, 120, 120).stroke_width(1),
                            ))
                            .map_err(|x| de(file, x))?;
                    }
                }
                for r in &step.vehicles {
                    if r.x < x0 - 5.0 || r.x > x1 + 5.0 {
                        continue;
                    }
                    let c = colour_of(r.id);
                    chart
                        .draw_series(std::iter::once(Polygon::new(
                            vehicle_polygon(r, 4.5, 2.0),
                            c.filled(),
                        )))
                        .map_err(|x| de(file, x))?;
                    chart
                        .draw_series(std::iter::once(Text::new(
                            format!("{} ({:.1} m/s)", r.id.0, r.v),
                            (r.x - 3.0, r.y + 2.4),
                            (FONT, 14).into_font().color(&BLACK),
                        )))
                        .map_err(|x| de(file, x))?;
                }
            }
            Environment::Intersection(ix) => {
                let r = view_radius(ix);
                let (cx, cy) = ix.center();
                let mut chart = ChartBuilder::on(&root)
                    .caption(format!("t = {:.1} s", step.time), (FONT, 22))
                    .margin(10)
                    .x_label_area_size(40)
                    .y_label_area_size(50)
                    .build_cartesian_2d((cx - r)..(cx + r), (cy - r)..(cy + r))
                    .map_err(|x| de(file, x))?;
                chart
                    .configure_mesh()
                    .disable_mesh()
                    .x_desc("x (m)")
                    .y_desc("y (m)")
                    .label_style((FONT, 14))
                    .axis_desc_style((FONT, 16))
                    .draw()
                    .map_err(|x| de(file, x))?;
                draw_intersection(&mut chart, ix, r).map_err(|x| de(file, x))?;
                for (k, rec) in step.vehicles.iter().enumerate() {
                    let c = colour_of(rec.id);
                    chart
                        .draw_series(std::iter::once(Polygon::new(
                            vehicle_polygon(rec, 4.5, 2.0),
                            c.filled(),
                        )))
                        .map_err(|x| de(file, x))?;
                    chart
                        .draw_series(std::iter::once(Text::new(
                            rec.id.0.to_string(),
                            (rec.x + 2.0, rec.y + 3.5),
                            (FONT, 18).into_font().color(&BLACK),
                        )))
                        .map_err(|x| de(file, x))?;
                    chart
                        .draw_series(std::iter::once(Text::new(
                            format!("v{} = {:.1} m/s", rec.id.0, rec.v),
                            (cx - r + 0.04 * r, cy + r - 0.08 * r - 0.1 * r * k as f64),
                            (FONT, 15).into_font().color(&c),
                        )))
                        .map_err(|x| de(file, x))?;
                }
            }
        }
        root.present().map_err(|x| de(file, x))?;
    }
    Ok(())
}
