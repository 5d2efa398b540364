//! Transverse deflection of the flexible links, in metres, from the modal coordinates:
//! link i deflects by wᵢ(x) = Σⱼ φᵢⱼ(x) qᵢⱼ (docs/model.md §1.3–1.4, §1.6), with the generated
//! mode shapes φ ([`GeneratedModel::mode_shape`]). [`LinkDeflection`] tabulates every shape once
//! at [`STATIONS`] equally spaced stations per link and then finds, with no allocation, each
//! flexible link's largest deflection ([`LinkPeak`]).
//!
//! # Station count and sampling error
//!
//! With Δx = l/(S − 1) between stations, the largest |w| is either at the root or the tip,
//! which are stations and sampled exactly, or at an interior extremum x* (w′(x*) = 0) within
//! Δx/2 of a station; by Taylor's theorem about x* that station is short of the peak by at
//! most max|w″|·Δx²/8. Each retained shape has max|φ″| = β² max|φ| (pinned-pinned:
//! √2β² sin βx; clamped-free: φ″/β² is the mirrored cantilever mode, whose largest value is
//! its free-end value 2 = |φ(l)|; a tip-loaded shape of a tip-tangent link, docs/model.md
//! §1.8, has max|φ″| between 1 and 4 times β² max|φ|, which scales its bound alike), so
//!
//! ```text
//! |w_peak| − |w_best station| ≤ (β_max Δx)²/8 · Σⱼ |qⱼ| max|φⱼ|,
//! ```
//!
//! a relative error ≤ (β_max Δx)²/8 when one mode dominates (and for any combination on a
//! pinned-pinned link, by Bernstein's inequality for its odd 2l-periodic extension).
//!
//! S = 65 (64 intervals, so the last station is x = 64·(l/64) = l exactly) gives
//! (β_max l/64)²/8 = 1.1·10⁻⁴ for one cantilever mode (βl = 1.8751), 3.0·10⁻⁴ for one
//! pinned-pinned mode (π), 6.7·10⁻⁴ for two cantilever modes (4.6941), 1.2·10⁻³ for two
//! pinned-pinned modes (2π) and 1.9·10⁻³ for three cantilever modes (7.8548), the retained
//! modes of every checked-in model; at the model files' limit of six modes it is 9.1·10⁻³
//! (clamped-free, 17.279) and 1.1·10⁻² (pinned-pinned, 6π). 33 stations would give four times
//! these, 0.75 % on chain3's last link. The table is S × (modes) numbers per link.
//!
//! The best interior station is then refined by the parabola through it and its two
//! neighbours. With s the sign of the best station's value, s·w there is at least its
//! neighbours', so the parabola is concave, its vertex lies within Δx/2 of the station and
//! its value is at least the station's: the refined peak is never further below the true one
//! than the bound above, and never above it by more than the parabola's interpolation error,
//! max|w‴|·Δx³/(9√3) (≈ (β_max Δx)³/(9√3) relative for one mode: 2.5·10⁻⁵ at βl = 4.6941,
//! 6.1·10⁻⁵ at 2π). `tests/tests/deflection.rs` asserts both sides against a dense scan.

use crate::model::GeneratedModel;
use serde::Serialize;

/// Stations per link, root to tip inclusive (see the module documentation for the error).
pub const STATIONS: usize = 65;

/// The largest deflection of one flexible link.
#[derive(Copy, Clone, Debug, Default, PartialEq, Serialize)]
pub struct LinkPeak {
    /// The link (0-based, in link order).
    pub link: usize,
    /// The signed deflection of largest magnitude (m), perpendicular to the link's
    /// undeflected axis (positive towards the frame's +y).
    pub deflection: f64,
    /// Where along the link (m from its root): the best station, moved to the vertex of the
    /// parabola through it and its neighbours when it is interior.
    pub x: f64,
    /// `|deflection| / l`.
    pub ratio: f64,
}

/// One flexible link's table.
#[derive(Clone, Debug)]
struct Flexible {
    link: usize,
    length: f64,
    /// Its first modal coordinate, among all the model's modes.
    first_mode: usize,
    modes: usize,
    /// `shapes[s * modes + j]` = φⱼ at station s.
    shapes: Vec<f64>,
}

/// Every mode's shape at [`STATIONS`] stations of each flexible link (a link with at least
/// one mode), built once per model; [`peaks`](LinkDeflection::peaks) does not allocate.
#[derive(Clone, Debug)]
pub struct LinkDeflection {
    flexible: Vec<Flexible>,
    /// Link index of each flexible link.
    links: Vec<usize>,
    /// Modal coordinates of the model.
    modes: usize,
}

impl LinkDeflection {
    /// Tabulates the mode shapes of model `M`.
    pub fn new<M: GeneratedModel<N>, const N: usize>() -> LinkDeflection {
        assert_eq!(M::MODE_LINK.len(), M::MODES, "{}: MODE_LINK", M::NAME);
        let mut flexible = Vec::new();
        let mut first_mode = 0;
        for (link, (&modes, &length)) in M::MODES_PER_LINK.iter().zip(M::LINK_LENGTHS).enumerate() {
            assert!(
                M::MODE_LINK[first_mode..first_mode + modes]
                    .iter()
                    .all(|&l| l == link),
                "{}: modal coordinates are link by link",
                M::NAME
            );
            if modes > 0 {
                let dx = length / (STATIONS - 1) as f64;
                let mut shapes = Vec::with_capacity(STATIONS * modes);
                for s in 0..STATIONS {
                    let x = s as f64 * dx;
                    shapes.extend((0..modes).map(|j| M::mode_shape(first_mode + j, x)));
                }
                flexible.push(Flexible {
                    link,
                    length,
                    first_mode,
                    modes,
                    shapes,
                });
            }
            first_mode += modes;
        }
        assert_eq!(first_mode, M::MODES, "{}: MODES_PER_LINK", M::NAME);
        let links = flexible.iter().map(|f| f.link).collect();
        LinkDeflection {
            flexible,
            links,
            modes: M::MODES,
        }
    }

    /// Number of flexible links: the length of the `out` of [`peaks`](Self::peaks).
    pub fn flexible_links(&self) -> usize {
        self.flexible.len()
    }

    /// Link index (0-based) of each flexible link, in link order.
    pub fn links(&self) -> &[usize] {
        &self.links
    }

    /// The largest deflection of each flexible link, in link order, for the model's modal
    /// coordinates `q` (`ζ[MODE_START..]`, `MODES` values), written to `out`
    /// ([`flexible_links`](Self::flexible_links) entries). At q = 0 every peak is 0 at the
    /// root. Panics on a length mismatch.
    pub fn peaks(&self, q: &[f64], out: &mut [LinkPeak]) {
        assert_eq!(q.len(), self.modes, "peaks: q has one value per mode");
        assert_eq!(
            out.len(),
            self.flexible.len(),
            "peaks: out has one entry per flexible link"
        );
        for (f, peak) in self.flexible.iter().zip(out.iter_mut()) {
            let q = &q[f.first_mode..f.first_mode + f.modes];
            let at = |s: usize| -> f64 {
                let row = &f.shapes[s * f.modes..(s + 1) * f.modes];
                row.iter().zip(q).map(|(phi, q)| phi * q).sum()
            };
            let (mut best, mut value) = (0, at(0));
            for s in 1..STATIONS {
                let w = at(s);
                if w.abs() > value.abs() {
                    (best, value) = (s, w);
                }
            }
            let dx = f.length / (STATIONS - 1) as f64;
            let mut x = best as f64 * dx;
            if best > 0 && best < STATIONS - 1 {
                // s·w at the best station and its neighbours: b ≥ a, b ≥ c, so a − 2b + c ≤ 0.
                let sign = if value < 0.0 { -1.0 } else { 1.0 };
                let (a, b, c) = (sign * at(best - 1), sign * value, sign * at(best + 1));
                let curvature = a - 2.0 * b + c;
                if curvature < 0.0 {
                    x += 0.5 * dx * (a - c) / curvature;
                    value = sign * (b - 0.125 * (a - c) * (a - c) / curvature);
                }
            }
            *peak = LinkPeak {
                link: f.link,
                deflection: value,
                x,
                ratio: value.abs() / f.length,
            };
        }
    }
}
