//! The subscription tasks: they validate what arrives on `/ego/state` and
//! `/traffic/vehicles`, store it in the shared inputs and wake the decision thread; and the
//! `/clock` hook that dates the inputs which came before the first clock.

use std::sync::Arc;

use futures::StreamExt;
use ros2_client::dds::Subscription;

use super::inputs::keep_scene;
use super::shared::{lock, RosClock, Shared};
use crate::ros::dds::clock::SimClock;
use crate::ros::msgs::{Time, VehicleState, VehicleStateArray};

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

/// Reads `/ego/state`: each sample checked by the planner, stored when acceptable.
pub(super) fn spawn_ego_reader(
    shared: &Arc<Shared>,
    clock: &RosClock,
    sub: Subscription<VehicleState>,
) {
    let shared = Arc::clone(shared);
    let clock = clock.clone();
    tokio::spawn(async move {
        let stream = sub.async_stream();
        futures::pin_mut!(stream);
        while let Some(m) = stream.next().await {
            let Ok((msg, _)) = m else {
                lock(&shared.inputs).undecodable("/ego/state");
                continue;
            };
            let now = clock.now_ns();
            let checked = shared.planner().check(&msg);
            let mut inp = lock(&shared.inputs);
            match checked {
                Ok(()) => inp.ego_accepted(msg, now),
                Err((kind, why)) => inp.ego_rejected(kind, why),
            }
            shared.wake.notify_all();
        }
    });
}

/// Reads `/traffic/vehicles`: each array screened by the planner; the accepted vehicles
/// replace the scene unless [`keep_scene`] says the last good one stays.
pub(super) fn spawn_traffic_reader(
    shared: &Arc<Shared>,
    clock: &RosClock,
    sub: Subscription<VehicleStateArray>,
) {
    let shared = Arc::clone(shared);
    let clock = clock.clone();
    tokio::spawn(async move {
        let stream = sub.async_stream();
        futures::pin_mut!(stream);
        while let Some(m) = stream.next().await {
            let Ok((msg, info)) = m else {
                lock(&shared.inputs).undecodable("/traffic/vehicles");
                continue;
            };
            let now = clock.now_ns();
            let planner = shared.planner();
            let ego_id = lock(&shared.inputs).ego.as_ref().map(|(e, _)| e.id);
            let screened = planner.screen(&msg.vehicles, ego_id);
            let publisher = format!("{:?}", info.publisher_gid());
            let stamp = msg.header.stamp.to_nanos();
            let mut inp = lock(&shared.inputs);
            for (r, why) in screened.rejected {
                inp.count(r, why);
            }
            match keep_scene(
                inp.current_scene(),
                &publisher,
                stamp,
                msg.vehicles.len(),
                screened.accepted.len(),
            ) {
                None => {
                    // Tracks see every state of an accepted scene at its arrival time
                    // (node clock; none before the first clock sample).
                    if let Some(t) = now {
                        planner.observe(&screened.accepted, t as f64 * 1e-9);
                    }
                    inp.scene_accepted(screened.accepted, now, stamp, publisher);
                }
                Some(why) => inp.scene_kept(why),
            }
            shared.wake.notify_all();
        }
    });
}
