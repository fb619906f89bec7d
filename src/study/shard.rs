//! Splitting a study's situation range into shards that run apart (on a cluster's job
//! engine, one task each) and merge back into the table of the whole range.
//!
//! Shard `I/N` (I counted from 0, as Kubernetes' `JOB_COMPLETION_INDEX` and Slurm's
//! `SLURM_ARRAY_TASK_ID` count) of situations `first..first + episodes` is a contiguous
//! block: the first `episodes % N` shards hold one situation more than the others. Contiguous
//! rather than strided because a shard is then an ordinary `--first/--episodes` range (its
//! output is that of a study run on the range, it can be re-run alone, and shards merge by
//! concatenating ranges), and because situations are independent draws, so contiguous blocks
//! cost the same on average: striding would not balance anything.
//!
//! A situation's outcome depends only on (seed, situation id, configuration) (see
//! [`super::situations`] and [`super::runner::behaviour_seed`]), never on the shard or the
//! number of threads it ran with.

use super::StudyError;
use std::fmt;

/// Shard `index` of `count` (`index < count`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    /// Parses `I/N` with `0 <= I < N`.
    pub fn parse(text: &str) -> Result<Self, StudyError> {
        let bad = |reason: String| StudyError::BadConfig {
            field: "shard",
            reason,
        };
        let (i, n) = text
            .split_once('/')
            .ok_or_else(|| bad(format!("'{text}' is not I/N (e.g. 0/8)")))?;
        let index: u64 = i.trim().parse().map_err(|_| {
            bad(format!(
                "'{i}' in '{text}' is not a shard index (0, 1, ...)"
            ))
        })?;
        let count: u64 = n
            .trim()
            .parse()
            .map_err(|_| bad(format!("'{n}' in '{text}' is not a number of shards")))?;
        if count == 0 {
            return Err(bad(format!(
                "'{text}': the number of shards must be at least 1"
            )));
        }
        if index >= count {
            return Err(bad(format!(
                "'{text}': shards are counted from 0, so the index must be below {count}"
            )));
        }
        Ok(Self { index, count })
    }

    /// This shard's situations of the range `first..first + episodes`, as (first, episodes).
    /// Refuses a split that would leave a shard without situations.
    pub fn range(self, first: u64, episodes: usize) -> Result<(u64, usize), StudyError> {
        let total = episodes as u64;
        if self.count > total {
            return Err(StudyError::BadConfig {
                field: "shard",
                reason: format!(
                    "{} shards of {episodes} situations would leave some empty: use at most {episodes}",
                    self.count
                ),
            });
        }
        let (base, extra) = (total / self.count, total % self.count);
        let start = first + self.index * base + self.index.min(extra);
        let len = base + u64::from(self.index < extra);
        Ok((start, len as usize))
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_tile_the_range_in_order() {
        for (episodes, count) in [(20, 8), (8, 8), (1, 1), (103, 7), (20000, 8)] {
            let mut next = 10;
            for index in 0..count {
                let (start, len) = Shard { index, count }.range(10, episodes).unwrap();
                assert_eq!(start, next, "{index}/{count} of {episodes}");
                assert!(len >= episodes / count as usize && len <= episodes / count as usize + 1);
                next = start + len as u64;
            }
            assert_eq!(next, 10 + episodes as u64);
        }
    }

    #[test]
    fn parse_refuses_what_is_not_a_shard() {
        assert_eq!(Shard::parse("3/8").unwrap(), Shard { index: 3, count: 8 });
        for bad in ["8/8", "1/0", "x/2", "1", "-1/2", "1/2/3", ""] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
        assert!(Shard { index: 0, count: 9 }.range(0, 8).is_err());
    }
}
