//! campaign.json: what a sweep directory holds — the campaign's identity (hash), its axes,
//! variants and run count, and which shard — so `flexarm sweep merge` and a resumed sweep can
//! check what they join without the campaign file.

use super::axes::AxisKind;
use super::campaign::Campaign;
use super::rows::format_number;
use serde::{Deserialize, Serialize};

/// Which runs a process does: those whose index ≡ `index` (mod `count`), 0-based, so
/// `--shard $SLURM_ARRAY_TASK_ID/N` and Kubernetes' `JOB_COMPLETION_INDEX` fit as they are.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// This shard, 0 ≤ index < count.
    pub index: usize,
    /// Shards in all.
    pub count: usize,
}

impl Shard {
    /// The whole campaign.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `I/N`.
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (i, n) = s
            .split_once('/')
            .ok_or_else(|| format!("{s:?} is not I/N (e.g. 0/4: the first of four shards)"))?;
        let (index, count): (usize, usize) = match (i.trim().parse(), n.trim().parse()) {
            (Ok(i), Ok(n)) => (i, n),
            _ => return Err(format!("{s:?} is not I/N with whole numbers (e.g. 0/4)")),
        };
        if count == 0 || index >= count {
            return Err(format!(
                "{s:?}: the shard index counts from 0 and must be below the shard count N ≥ 1"
            ));
        }
        Ok(Shard { index, count })
    }

    /// True when run `index` belongs to this shard.
    pub fn holds(&self, index: usize) -> bool {
        index % self.count == self.index
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// One axis as summary.json and the figures need it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxisRecord {
    /// Scenario field.
    pub field: String,
    /// `grid`, `logspace` or `random`.
    pub kind: String,
    /// A grid's values as runs.csv writes them.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub values: Vec<String>,
    /// A random axis's bounds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<[f64; 2]>,
    /// The axis in words.
    pub describe: String,
}

/// campaign.json.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The campaign file, as given.
    pub campaign: String,
    /// Its description.
    pub description: String,
    /// FNV-1a of the flexarm version, the campaign file and its scenarios.
    pub hash: String,
    /// The flexarm version that ran it.
    pub flexarm: String,
    /// Campaign seed.
    pub seed: u64,
    /// Random draws per grid point.
    pub samples: usize,
    /// Runs in the whole campaign.
    pub runs: usize,
    /// Variant names, in order.
    pub variants: Vec<String>,
    /// Axes, in order.
    pub axes: Vec<AxisRecord>,
    /// Metrics drawn.
    pub plots: Vec<String>,
    /// Longest run (s).
    pub duration: f64,
    /// Which shard this directory holds.
    pub shard: Shard,
    /// Runs in this shard.
    pub shard_runs: usize,
}

impl Manifest {
    /// The manifest of `campaign`'s shard `shard`.
    pub fn new(campaign: &Campaign, shard: Shard) -> Manifest {
        let runs = campaign.runs();
        Manifest {
            campaign: campaign.file.clone(),
            description: campaign.description.clone(),
            hash: campaign.hash.clone(),
            flexarm: env!("CARGO_PKG_VERSION").to_string(),
            seed: campaign.seed,
            samples: campaign.samples,
            runs,
            variants: campaign.variants.iter().map(|v| v.name.clone()).collect(),
            axes: campaign
                .axes
                .iter()
                .map(|a| match &a.kind {
                    AxisKind::Grid { values, log } => AxisRecord {
                        field: a.field.clone(),
                        kind: if *log { "logspace" } else { "grid" }.into(),
                        values: values.iter().map(cell).collect(),
                        bounds: None,
                        describe: a.describe(),
                    },
                    AxisKind::Random(d) => {
                        let (lo, hi) = d.bounds();
                        AxisRecord {
                            field: a.field.clone(),
                            kind: "random".into(),
                            values: Vec::new(),
                            bounds: Some([lo, hi]),
                            describe: a.describe(),
                        }
                    }
                })
                .collect(),
            plots: campaign.plots.clone(),
            duration: campaign.duration,
            shard,
            shard_runs: (0..runs).filter(|&i| shard.holds(i)).count(),
        }
    }

    /// The same campaign as a whole (what merged shards are).
    pub fn whole(&self) -> Manifest {
        Manifest {
            shard: Shard::ALL,
            shard_runs: self.runs,
            ..self.clone()
        }
    }

    /// runs.csv's leading columns.
    pub fn leading_columns(&self) -> Vec<String> {
        ["index", "variant"]
            .into_iter()
            .map(String::from)
            .chain(self.axes.iter().map(|a| a.field.clone()))
            .chain(["seed", "status", "error"].into_iter().map(String::from))
            .collect()
    }
}

/// An axis value as a runs.csv cell.
pub fn cell(v: &super::axes::AxisValue) -> String {
    match v {
        super::axes::AxisValue::Number(x) => format_number(*x),
        other => other.to_string(),
    }
}
