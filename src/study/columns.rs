//! The columns of a study on a map: each ego over the same situations, in parallel.

use super::StudyError;
use rayon::prelude::*;

/// `episode(ego, k)` for each of `egos` (one column each) and every situation
/// `first..first + episodes`, in parallel on the current rayon pool; `progress` is called once
/// per finished episode. Each situation's result depends on `(ego, k)` only, so the columns
/// are the same whatever the threads.
pub fn over_situations<E, T>(
    egos: &[E],
    first: u64,
    episodes: usize,
    progress: &(dyn Fn() + Sync),
    episode: impl Fn(E, u64) -> Result<T, StudyError> + Sync,
) -> Result<Vec<Vec<T>>, StudyError>
where
    E: Copy + Sync,
    T: Send,
{
    egos.iter()
        .map(|&ego| {
            (first..first + episodes as u64)
                .into_par_iter()
                .map(|k| {
                    let r = episode(ego, k);
                    progress();
                    r
                })
                .collect()
        })
        .collect()
}
