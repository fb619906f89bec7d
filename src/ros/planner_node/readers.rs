//! The subscription tasks: they read what arrives on the ego and objects inputs
//! (`input.ego`, `input.objects`: the native messages or the ecosystem's), validate it, store it in the shared inputs and wake the decision thread; and the
//! `/clock` hook that dates the inputs which came before the first clock.

use std::sync::Arc;

use futures::StreamExt;
use ros2_client::dds::Subscription;

use super::inputs::keep_scene;
use super::shared::{lock, RosClock, Shared};
use crate::ros::dds::clock::SimClock;
use crate::ros::ecosystem::inputs::Converted;
use crate::ros::msgs::{RosMessage, Time, VehicleState, VehicleStateArray};
use crate::ros::planner::{PlannerConfig, Rejection};

/// Wakes the decision thread on every accepted `/clock` sample; the first one also dates
/// the inputs that arrived before it.
pub(super) fn hook_clock(shared: &Arc<Shared>, clock: &SimClock) {
    let s = Arc::clone(shared);
    let c2 = clock.clone();
    clock.on_change(Arc::new(move || {
        lock(&s.inputs).clock_ticked(|| c2.now().map(Time::to_nanos));
        s.wake.notify_all();
    }));
}

/// When the tracks see the states of a scene stamped `stamp` that arrived at `now` (node
/// clock; `None` before the first clock sample): with the system clock, at its arrival
/// (none before a clock); with sim time, at its stamp, the instant it is of, so that the
/// tracks do not depend on whether the sample came before or after `/clock` reached that
/// instant (a bridge publishes both back to back, on different topics). A stamp farther
/// than `timeout` from a running clock is not sim time: arrival time then.
fn observed_at(clock: &RosClock, now: Option<i64>, stamp: i64, timeout: f64) -> Option<i64> {
    match (clock, now) {
        (RosClock::Sim(_), Some(n)) if ((n - stamp).abs() as f64) * 1e-9 > timeout => Some(n),
        (RosClock::Sim(_), _) => Some(stamp),
        (RosClock::System, now) => now,
    }
}

/// An ego state as the planner reads it from a message of type `M`, or why it is none.
pub(super) type ReadEgo<M> = fn(&M, &PlannerConfig) -> Result<VehicleState, (Rejection, String)>;

/// The vehicles of a message of type `M` (an array), as the planner reads them.
pub(super) type ReadScene<M> = fn(M, &PlannerConfig) -> Converted;

/// The native ego state as it is.
pub(super) fn native_ego(
    m: &VehicleState,
    _: &PlannerConfig,
) -> Result<VehicleState, (Rejection, String)> {
    Ok(m.clone())
}

/// The native array as it is (the planner screens its length and each vehicle).
pub(super) fn native_scene(m: VehicleStateArray, _: &PlannerConfig) -> Converted {
    Converted {
        received: m.vehicles.len(),
        header: m.header,
        vehicles: m.vehicles,
        ..Converted::default()
    }
}

/// Reads the ego input `topic`: each sample read as a vehicle state (`read`), checked by
/// the planner, stored when acceptable.
pub(super) fn spawn_ego_reader<M: RosMessage + Sync>(
    shared: &Arc<Shared>,
    clock: &RosClock,
    sub: Subscription<M>,
    topic: String,
    read: ReadEgo<M>,
) {
    let shared = Arc::clone(shared);
    let clock = clock.clone();
    tokio::spawn(async move {
        let stream = sub.async_stream();
        futures::pin_mut!(stream);
        while let Some(m) = stream.next().await {
            let Ok((msg, _)) = m else {
                lock(&shared.inputs).undecodable(&topic);
                continue;
            };
            let now = clock.now_ns();
            let planner = shared.planner();
            let checked = read(&msg, &planner.cfg).and_then(|v| planner.check(&v).map(|()| v));
            let mut inp = lock(&shared.inputs);
            match checked {
                Ok(v) => inp.ego_accepted(v, now),
                Err((kind, why)) => inp.ego_rejected(kind, why),
            }
            shared.wake.notify_all();
        }
    });
}

/// Reads the objects input `topic`: each array read as vehicle states (`read`, whose
/// rejections are counted) and screened by the planner; the accepted vehicles replace the
/// scene unless [`keep_scene`] says the last good one stays.
pub(super) fn spawn_traffic_reader<M: RosMessage + Sync>(
    shared: &Arc<Shared>,
    clock: &RosClock,
    sub: Subscription<M>,
    topic: String,
    read: ReadScene<M>,
) {
    let shared = Arc::clone(shared);
    let clock = clock.clone();
    tokio::spawn(async move {
        let stream = sub.async_stream();
        futures::pin_mut!(stream);
        while let Some(m) = stream.next().await {
            let Ok((msg, info)) = m else {
                lock(&shared.inputs).undecodable(&topic);
                continue;
            };
            let now = clock.now_ns();
            let planner = shared.planner();
            let incoming = read(msg, &planner.cfg);
            let ego_id = lock(&shared.inputs).ego.as_ref().map(|(e, _)| e.id);
            let screened = planner.screen(&incoming.vehicles, ego_id);
            let publisher = format!("{:?}", info.publisher_gid());
            let stamp = incoming.header.stamp.to_nanos();
            let mut inp = lock(&shared.inputs);
            for (r, why) in incoming.rejected.into_iter().chain(screened.rejected) {
                inp.count(r, why);
            }
            for why in incoming.path_rejections {
                inp.path_rejected(why);
            }
            match keep_scene(
                inp.current_scene(),
                &publisher,
                stamp,
                incoming.received,
                screened.accepted.len(),
            ) {
                None => {
                    if let Some(t) = observed_at(&clock, now, stamp, planner.cfg.state_timeout) {
                        planner.observe(&screened.accepted, t as f64 * 1e-9);
                        // Paths only of the vehicles the screen accepted.
                        let paths = incoming
                            .paths
                            .into_iter()
                            .filter(|(id, _)| screened.accepted.iter().any(|v| v.id == *id));
                        planner.expect_paths(paths, t as f64 * 1e-9);
                    }
                    inp.scene_accepted(screened.accepted, now, stamp, publisher);
                }
                Some(why) => inp.scene_kept(why),
            }
            shared.wake.notify_all();
        }
    });
}
