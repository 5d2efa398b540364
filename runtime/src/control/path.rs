//! Desired joint paths θd(t) with exact θ̇d, θ̈d, from a scenario's `[path]`: the paper's path,
//! sinusoids, via-points joined by quintics, or a CSV file through a natural cubic spline.

use flexarm_input::{number, InputError, Source};
use serde::Deserialize;
use std::io::Read;

/// Ω of the paper's path θd = [cos Ωt, 1 + sin Ωt] (rad/s).
pub const PAPER_OMEGA: f64 = 0.2 * std::f64::consts::PI;
/// Largest |angle| accepted in a path (rad): the simulator's coordinate range.
pub const MAX_ABS_ANGLE: f64 = 1.0e6;
/// Highest sinusoid frequency accepted (Hz): the highest control rate.
pub const MAX_FREQUENCY: f64 = 1.0e6;
/// Latest via-point or CSV time accepted (s).
pub const MAX_TIME: f64 = 1.0e9;
/// Shortest interval between consecutive times (s), so the segments' derivatives stay finite.
pub const MIN_SPACING: f64 = 1.0e-9;
/// Most via-points or CSV rows.
pub const MAX_POINTS: usize = 1_000_000;
/// Largest CSV file read (bytes, 256 MiB).
pub const MAX_CSV_BYTES: u64 = 256 << 20;

/// The `[path]` table as written; [`Path::from_raw`] validates it.
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "kebab-case")]
pub enum RawPath {
    /// The paper's path on joints 1–2, zero on the others (a struct variant, so that unknown
    /// keys are refused).
    Paper {},
    /// θd,i = offsetᵢ + amplitudeᵢ sin(2π frequencyᵢ t + phaseᵢ).
    Sinusoid {
        /// rad, one per joint (default 0).
        offset: Option<Vec<f64>>,
        /// rad, one per joint.
        amplitude: Vec<f64>,
        /// Hz, one per joint.
        frequency: Vec<f64>,
        /// rad, one per joint (default 0).
        phase: Option<Vec<f64>>,
    },
    /// Via-points joined by quintic segments.
    Points {
        /// s, strictly increasing, ≥ 0.
        times: Vec<f64>,
        /// rad, one row (one value per joint) per time.
        positions: Vec<Vec<f64>>,
        /// `"quintic"` (default) or `"minimum-jerk"`; a string so that a bad value is located.
        segments: Option<String>,
    },
    /// A CSV file `t,<one column per joint>` through a natural cubic spline.
    Csv {
        /// Relative to the scenario file's directory.
        file: String,
    },
}

/// How `kind = "points"` joins its via-points.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Rule {
    /// Passes through the interior via-points: the zero-end-slope cubic spline's rates and
    /// accelerations there, rest (zero rate and acceleration) at the first and last.
    Quintic,
    /// Rest to rest: zero rate and acceleration at every via-point.
    MinimumJerk,
}

/// A validated desired joint path; evaluating it allocates nothing.
#[derive(Clone, Debug, PartialEq, Default)]
pub enum Path {
    /// θd = [cos Ωt, 1 + sin Ωt] on joints 1–2 (Ω = [`PAPER_OMEGA`]), zero on any others.
    #[default]
    Paper,
    /// One sinusoid per joint.
    Sinusoid(Sinusoids),
    /// Via-points joined by quintic segments, held outside their times.
    Points(Segments),
    /// A natural cubic spline through CSV samples, held outside their times.
    Spline(Spline),
}

/// θd,i = cᵢ + aᵢ sin(ωᵢ t + φᵢ).
#[derive(Clone, Debug, PartialEq)]
pub struct Sinusoids {
    offset: Vec<f64>,
    amplitude: Vec<f64>,
    omega: Vec<f64>,
    phase: Vec<f64>,
}

/// Quintic segments θ = Σ cₘ sᵐ in s = (t − tₖ)/(tₖ₊₁ − tₖ), coefficients segment-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Segments {
    joints: usize,
    times: Vec<f64>,
    coefficients: Vec<[f64; 6]>,
    last: Vec<f64>,
}

/// Knot values and second derivatives of a cubic spline, knot-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline {
    joints: usize,
    times: Vec<f64>,
    values: Vec<f64>,
    second: Vec<f64>,
}

/// How a cubic spline ends.
#[derive(Copy, Clone, PartialEq, Eq)]
enum End {
    /// Zero second derivative.
    Natural,
    /// Zero first derivative.
    Rest,
}

impl Path {
    /// Joints the path is for; None for the paper's, which fits any number.
    pub fn joints(&self) -> Option<usize> {
        match self {
            Path::Paper => None,
            Path::Sinusoid(s) => Some(s.offset.len()),
            Path::Points(p) => Some(p.joints),
            Path::Spline(s) => Some(s.joints),
        }
    }

    /// When the path comes to rest for good (s): its last via-point or sample; None for the
    /// paper's and the sinusoids, which never end.
    pub fn end(&self) -> Option<f64> {
        match self {
            Path::Paper | Path::Sinusoid(_) => None,
            Path::Points(p) => p.times.last().copied(),
            Path::Spline(s) => s.times.last().copied(),
        }
    }

    /// θd, θ̇d, θ̈d at `t`, one entry per joint; entries past the path's joints are zero.
    pub fn evaluate(&self, t: f64, theta: &mut [f64], rate: &mut [f64], acc: &mut [f64]) {
        debug_assert!(theta.len() == rate.len() && rate.len() == acc.len());
        let n = theta.len().min(rate.len()).min(acc.len());
        let filled = match self {
            Path::Paper => {
                // The expressions of the paper path as first written, so values are bit-identical.
                let w = PAPER_OMEGA;
                let (s, c) = (w * t).sin_cos();
                let rows = [(c, -w * s, -w * w * c), (1.0 + s, w * c, -w * w * s)];
                for (i, &(p, v, a)) in rows.iter().enumerate().take(n) {
                    (theta[i], rate[i], acc[i]) = (p, v, a);
                }
                n.min(2)
            }
            Path::Sinusoid(s) => {
                let m = n.min(s.offset.len());
                for i in 0..m {
                    let (a, w) = (s.amplitude[i], s.omega[i]);
                    let (sn, cs) = (w * t + s.phase[i]).sin_cos();
                    (theta[i], rate[i], acc[i]) =
                        (s.offset[i] + a * sn, a * w * cs, -a * w * w * sn);
                }
                m
            }
            Path::Points(p) => {
                let m = n.min(p.joints);
                match segment(&p.times, t) {
                    Place::Before => {
                        for i in 0..m {
                            (theta[i], rate[i], acc[i]) = (p.coefficients[i][0], 0.0, 0.0);
                        }
                    }
                    Place::After => {
                        for i in 0..m {
                            (theta[i], rate[i], acc[i]) = (p.last[i], 0.0, 0.0);
                        }
                    }
                    Place::In(k) => {
                        p.on_segment(k, t, &mut theta[..m], &mut rate[..m], &mut acc[..m])
                    }
                }
                m
            }
            Path::Spline(s) => {
                let (j, m) = (s.joints, n.min(s.joints));
                match segment(&s.times, t) {
                    Place::Before => {
                        for i in 0..m {
                            (theta[i], rate[i], acc[i]) = (s.values[i], 0.0, 0.0);
                        }
                    }
                    Place::After => {
                        let last = (s.times.len() - 1) * j;
                        for i in 0..m {
                            (theta[i], rate[i], acc[i]) = (s.values[last + i], 0.0, 0.0);
                        }
                    }
                    Place::In(k) => {
                        s.on_segment(k, t, &mut theta[..m], &mut rate[..m], &mut acc[..m])
                    }
                }
                m
            }
        };
        for x in [theta, rate, acc] {
            if let Some(rest) = x.get_mut(filled..) {
                rest.fill(0.0);
            }
        }
    }

    /// Validates a `[path]` table for `joints` joints; a CSV file is read here, relative to
    /// `base_dir` (the scenario file's directory). Errors name the field (`path.times[3]`).
    pub fn from_raw(
        raw: &RawPath,
        src: &Source,
        base_dir: &std::path::Path,
        joints: usize,
    ) -> Result<Path, InputError> {
        match raw {
            RawPath::Paper {} => Ok(Path::Paper),
            RawPath::Sinusoid {
                offset,
                amplitude,
                frequency,
                phase,
            } => {
                let zeros = vec![0.0; joints];
                let offset = offset.as_ref().unwrap_or(&zeros);
                let phase = phase.as_ref().unwrap_or(&zeros);
                for (name, v) in [
                    ("offset", offset),
                    ("amplitude", amplitude),
                    ("frequency", frequency),
                    ("phase", phase),
                ] {
                    per_joint(src, &format!("path.{name}"), v.len(), joints)?;
                }
                for (name, v) in [("offset", offset), ("amplitude", amplitude)] {
                    for (i, &x) in v.iter().enumerate() {
                        angle(x).map_err(|m| src.error(&format!("path.{name}[{i}]"), m))?;
                    }
                }
                for (i, &f) in frequency.iter().enumerate() {
                    if !(f.is_finite() && (0.0..=MAX_FREQUENCY).contains(&f)) {
                        return Err(src.error(
                            &format!("path.frequency[{i}]"),
                            format!(
                                "must be a frequency in [0, {MAX_FREQUENCY:e}] Hz, got {}",
                                number(f)
                            ),
                        ));
                    }
                }
                for (i, &x) in phase.iter().enumerate() {
                    if !x.is_finite() {
                        return Err(src.error(
                            &format!("path.phase[{i}]"),
                            format!("must be a finite phase in rad, got {}", number(x)),
                        ));
                    }
                }
                Ok(Path::Sinusoid(Sinusoids {
                    offset: offset.clone(),
                    amplitude: amplitude.clone(),
                    omega: frequency
                        .iter()
                        .map(|f| std::f64::consts::TAU * f)
                        .collect(),
                    phase: phase.clone(),
                }))
            }
            RawPath::Points {
                times,
                positions,
                segments,
            } => {
                let n = times.len();
                if n < 2 {
                    return Err(src.error(
                        "path.times",
                        format!("needs at least 2 via-points, got {n}"),
                    ));
                }
                if n > MAX_POINTS {
                    return Err(src.error(
                        "path.times",
                        format!("has {n} via-points; at most {MAX_POINTS}"),
                    ));
                }
                for (k, &t) in times.iter().enumerate() {
                    let prev = k
                        .checked_sub(1)
                        .map(|j| (times[j], format!("path.times[{j}]")));
                    time(t, prev.as_ref().map(|(p, name)| (*p, name.as_str())))
                        .map_err(|m| src.error(&format!("path.times[{k}]"), m))?;
                }
                if positions.len() != n {
                    return Err(src.error(
                        "path.positions",
                        format!(
                            "needs {n} rows (one per entry of path.times), got {}",
                            positions.len()
                        ),
                    ));
                }
                let mut values = Vec::with_capacity(n * joints);
                for (k, row) in positions.iter().enumerate() {
                    per_joint(src, &format!("path.positions[{k}]"), row.len(), joints)?;
                    for (i, &x) in row.iter().enumerate() {
                        angle(x).map_err(|m| src.error(&format!("path.positions[{k}][{i}]"), m))?;
                    }
                    values.extend_from_slice(row);
                }
                let rule = match segments.as_deref() {
                    None | Some("quintic") => Rule::Quintic,
                    Some("minimum-jerk") => Rule::MinimumJerk,
                    Some(other) => {
                        return Err(src.error(
                            "path.segments",
                            format!("must be \"quintic\" or \"minimum-jerk\", got {other:?}"),
                        ))
                    }
                };
                Ok(Path::Points(Segments::new(
                    times.clone(),
                    &values,
                    joints,
                    rule,
                )))
            }
            RawPath::Csv { file } => {
                let resolved = base_dir.join(file);
                let name = resolved.display().to_string();
                let text = read_limited(&resolved, MAX_CSV_BYTES)
                    .map_err(|m| src.error("path.file", format!("cannot read {name}: {m}")))?;
                let (times, values) = parse_csv(&text, &name, joints, MAX_POINTS)?;
                Ok(Path::Spline(Spline::new(times, values, joints)))
            }
        }
    }
}

/// Where `t` falls among increasing `times`.
enum Place {
    /// Before the first time.
    Before,
    /// In segment k, tₖ ≤ t < tₖ₊₁.
    In(usize),
    /// At or after the last time (and for NaN).
    After,
}

/// Segment lookup by binary search: O(log n), no allocation.
fn segment(times: &[f64], t: f64) -> Place {
    if t.is_nan() {
        return Place::After;
    }
    match times.partition_point(|&tk| tk <= t) {
        0 => Place::Before,
        k if k >= times.len() => Place::After,
        k => Place::In(k - 1),
    }
}

impl Segments {
    /// Quintic segments through `values` (knot-major) at `times` with the rates and
    /// accelerations `rule` sets at the via-points.
    fn new(times: Vec<f64>, values: &[f64], joints: usize, rule: Rule) -> Segments {
        let n = times.len();
        let (mut rate, mut acc) = (vec![0.0; n * joints], vec![0.0; n * joints]);
        if rule == Rule::Quintic {
            let m = second_derivatives(&times, values, joints, End::Rest);
            for k in 1..n - 1 {
                let h = times[k + 1] - times[k];
                for i in 0..joints {
                    let (y0, y1) = (values[k * joints + i], values[(k + 1) * joints + i]);
                    let (m0, m1) = (m[k * joints + i], m[(k + 1) * joints + i]);
                    rate[k * joints + i] = (y1 - y0) / h - h * (2.0 * m0 + m1) / 6.0;
                    acc[k * joints + i] = m0;
                }
            }
        }
        let mut coefficients = Vec::with_capacity((n - 1) * joints);
        for k in 0..n - 1 {
            let h = times[k + 1] - times[k];
            for i in 0..joints {
                let (a, b) = (k * joints + i, (k + 1) * joints + i);
                coefficients.push(quintic(
                    [values[a], rate[a], acc[a]],
                    [values[b], rate[b], acc[b]],
                    h,
                ));
            }
        }
        let last = values[(n - 1) * joints..].to_vec();
        Segments {
            joints,
            times,
            coefficients,
            last,
        }
    }

    /// θ, θ̇, θ̈ on segment `k` at `t` (also its limit at the segment's end, for tests).
    fn on_segment(&self, k: usize, t: f64, theta: &mut [f64], rate: &mut [f64], acc: &mut [f64]) {
        let h = self.times[k + 1] - self.times[k];
        let s = (t - self.times[k]) / h;
        let row = &self.coefficients[k * self.joints..(k + 1) * self.joints];
        for (i, c) in row.iter().enumerate().take(theta.len()) {
            theta[i] = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
            let d1 = c[1] + s * (2.0 * c[2] + s * (3.0 * c[3] + s * (4.0 * c[4] + s * 5.0 * c[5])));
            let d2 = 2.0 * c[2] + s * (6.0 * c[3] + s * (12.0 * c[4] + s * 20.0 * c[5]));
            rate[i] = d1 / h;
            acc[i] = d2 / (h * h);
        }
    }
}

/// Coefficients in s ∈ [0, 1] of the quintic with value, rate and acceleration `p0` at s = 0
/// and `p1` at s = 1, on a segment `h` seconds long.
fn quintic(p0: [f64; 3], p1: [f64; 3], h: f64) -> [f64; 6] {
    let (v0, a0) = (p0[1] * h, p0[2] * h * h);
    let (v1, a1) = (p1[1] * h, p1[2] * h * h);
    // What c3 s³ + c4 s⁴ + c5 s⁵ must add at s = 1 to value, slope and curvature.
    let d = p1[0] - p0[0] - v0 - 0.5 * a0;
    let e = v1 - v0 - a0;
    let f = a1 - a0;
    [
        p0[0],
        v0,
        0.5 * a0,
        10.0 * d - 4.0 * e + 0.5 * f,
        -15.0 * d + 7.0 * e - f,
        6.0 * d - 3.0 * e + 0.5 * f,
    ]
}

impl Spline {
    /// The natural cubic spline (zero second derivative at both ends) through `values`
    /// (knot-major) at `times`.
    fn new(times: Vec<f64>, values: Vec<f64>, joints: usize) -> Spline {
        let second = second_derivatives(&times, &values, joints, End::Natural);
        Spline {
            joints,
            times,
            values,
            second,
        }
    }

    /// θ, θ̇, θ̈ on segment `k` at `t` (also its limit at the segment's end, for tests).
    fn on_segment(&self, k: usize, t: f64, theta: &mut [f64], rate: &mut [f64], acc: &mut [f64]) {
        let j = self.joints;
        let h = self.times[k + 1] - self.times[k];
        let s = (t - self.times[k]) / h;
        let u = 1.0 - s;
        for i in 0..theta.len().min(j) {
            let (y0, y1) = (self.values[k * j + i], self.values[(k + 1) * j + i]);
            let (m0, m1) = (self.second[k * j + i], self.second[(k + 1) * j + i]);
            theta[i] =
                u * y0 + s * y1 + h * h / 6.0 * ((u * u * u - u) * m0 + (s * s * s - s) * m1);
            rate[i] =
                (y1 - y0) / h + h / 6.0 * ((1.0 - 3.0 * u * u) * m0 + (3.0 * s * s - 1.0) * m1);
            acc[i] = u * m0 + s * m1;
        }
    }
}

/// Second derivatives at the knots (knot-major) of the C² cubic spline through `values` at
/// `times` with `end` conditions: the tridiagonal system solved by the Thomas algorithm.
fn second_derivatives(times: &[f64], values: &[f64], joints: usize, end: End) -> Vec<f64> {
    let n = times.len();
    let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    // Rows: sub[k] M[k-1] + diag[k] M[k] + sup[k] M[k+1] = rhs[k].
    let (mut sub, mut diag, mut sup) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for k in 1..n - 1 {
        (sub[k], diag[k], sup[k]) = (h[k - 1], 2.0 * (h[k - 1] + h[k]), h[k]);
    }
    match end {
        End::Natural => (diag[0], diag[n - 1]) = (1.0, 1.0),
        End::Rest => {
            (diag[0], sup[0]) = (2.0 * h[0], h[0]);
            (sub[n - 1], diag[n - 1]) = (h[n - 2], 2.0 * h[n - 2]);
        }
    }
    // Forward elimination of the matrix, shared by every joint; it is diagonally dominant.
    let mut pivot = vec![0.0; n];
    let mut upper = vec![0.0; n];
    for k in 0..n {
        pivot[k] = diag[k] - if k > 0 { sub[k] * upper[k - 1] } else { 0.0 };
        upper[k] = sup[k] / pivot[k];
    }
    let mut out = vec![0.0; n * joints];
    let mut x = vec![0.0; n];
    for i in 0..joints {
        let slope = |k: usize| (values[(k + 1) * joints + i] - values[k * joints + i]) / h[k];
        for k in 0..n {
            let rhs = if k == 0 {
                if end == End::Rest {
                    6.0 * slope(0)
                } else {
                    0.0
                }
            } else if k == n - 1 {
                if end == End::Rest {
                    -6.0 * slope(n - 2)
                } else {
                    0.0
                }
            } else {
                6.0 * (slope(k) - slope(k - 1))
            };
            let prev = if k > 0 { sub[k] * x[k - 1] } else { 0.0 };
            x[k] = (rhs - prev) / pivot[k];
        }
        for k in (0..n - 1).rev() {
            x[k] -= upper[k] * x[k + 1];
        }
        for k in 0..n {
            out[k * joints + i] = x[k];
        }
    }
    out
}

/// Error unless a per-joint field has one value per joint.
fn per_joint(src: &Source, field: &str, got: usize, joints: usize) -> Result<(), InputError> {
    if got == joints {
        Ok(())
    } else {
        Err(src.error(
            field,
            format!("needs {joints} values (one per joint), got {got}"),
        ))
    }
}

/// The message for an angle outside the accepted range.
fn angle(x: f64) -> Result<(), String> {
    if x.is_finite() && x.abs() <= MAX_ABS_ANGLE {
        Ok(())
    } else {
        Err(format!(
            "must be a finite angle within ±{MAX_ABS_ANGLE:e} rad, got {}",
            number(x)
        ))
    }
}

/// The message for a time outside [0, MAX_TIME] or not [`MIN_SPACING`] after `prev` (its
/// value and how to name it).
fn time(t: f64, prev: Option<(f64, &str)>) -> Result<(), String> {
    if !(t.is_finite() && (0.0..=MAX_TIME).contains(&t)) {
        return Err(format!(
            "must be a time in [0, {MAX_TIME:e}] s, got {}",
            number(t)
        ));
    }
    match prev {
        // Both are finite here, so the difference is never NaN.
        Some((p, name)) if t - p < MIN_SPACING => Err(format!(
            "must be at least {MIN_SPACING:e} s after {name} = {} (times increase strictly), got {}",
            number(p),
            number(t)
        )),
        _ => Ok(()),
    }
}

/// The file's text if it is at most `limit` bytes of UTF-8, else why not.
fn read_limited(file: &std::path::Path, limit: u64) -> Result<String, String> {
    let f = std::fs::File::open(file).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    f.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > limit {
        return Err(format!("larger than {limit} bytes, the most accepted"));
    }
    String::from_utf8(bytes).map_err(|_| "stream did not contain valid UTF-8".to_string())
}

/// Times and knot-major values of CSV text `t,<one column per joint>` (at most `max_rows`
/// rows); errors name the file `name`, the line and the column.
fn parse_csv(
    text: &str,
    name: &str,
    joints: usize,
    max_rows: usize,
) -> Result<(Vec<f64>, Vec<f64>), InputError> {
    let err = |line: Option<usize>, field: &str, message: String| InputError {
        file: name.to_string(),
        line,
        field: field.to_string(),
        message,
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(k, l)| (k + 1, l))
        .filter(|(_, l)| !l.trim().is_empty());
    let shape = "the header is t,<one name per joint>";
    let Some((at, header)) = lines.next() else {
        return Err(err(
            None,
            "<csv>",
            format!("is empty; {shape}, then at least 2 rows"),
        ));
    };
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let line = Some(at);
    if names[0] != "t" {
        return Err(err(
            line,
            "<header>",
            format!("first column must be named t ({shape}), got {:?}", names[0]),
        ));
    }
    if names.len() != joints + 1 {
        return Err(err(
            line,
            "<header>",
            format!(
                "needs {} columns (t and one per joint), got {}",
                joints + 1,
                names.len()
            ),
        ));
    }
    for (k, n) in names.iter().enumerate() {
        if n.is_empty() {
            return Err(err(
                line,
                "<header>",
                format!("column {} has no name ({shape})", k + 1),
            ));
        }
        if names[..k].contains(n) {
            return Err(err(
                line,
                "<header>",
                format!("column names must differ; {n:?} appears twice"),
            ));
        }
    }
    let (mut times, mut values) = (Vec::new(), Vec::new());
    for (at, row) in lines {
        let line = Some(at);
        if times.len() == max_rows {
            return Err(err(
                line,
                "<csv>",
                format!("has more than {max_rows} rows; at most {max_rows}"),
            ));
        }
        let cells = row.split(',').count();
        if cells != joints + 1 {
            return Err(err(
                line,
                "<row>",
                format!(
                    "needs {} cells (t and one per joint, as the header), got {cells}",
                    joints + 1
                ),
            ));
        }
        for (k, cell) in row.split(',').map(str::trim).enumerate() {
            let x: f64 = cell
                .parse()
                .map_err(|_| err(line, names[k], format!("must be a number, got {cell:?}")))?;
            if k == 0 {
                let prev = times.last().map(|&p| (p, "the previous row's t"));
                time(x, prev).map_err(|m| err(line, "t", m))?;
                times.push(x);
            } else {
                angle(x).map_err(|m| err(line, names[k], m))?;
                values.push(x);
            }
        }
    }
    if times.len() < 2 {
        return Err(err(
            None,
            "<csv>",
            format!(
                "needs at least 2 rows after the header (a spline needs 2 points), got {}",
                times.len()
            ),
        ));
    }
    Ok((times, values))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `control::reference::paper_path` as it was before this module, verbatim: the reference.
    fn paper_path(t: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
        let w = PAPER_OMEGA;
        let (s, c) = (w * t).sin_cos();
        ([c, 1.0 + s], [-w * s, w * c], [-w * w * c, -w * w * s])
    }

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Doc {
        path: RawPath,
    }

    /// The path of scenario text `text` for `joints` joints, CSV files relative to `dir`.
    fn path_in(text: &str, dir: &std::path::Path, joints: usize) -> Result<Path, InputError> {
        let src = Source {
            file: "s.toml",
            text,
        };
        let doc: Doc = src.parse()?;
        Path::from_raw(&doc.path, &src, dir, joints)
    }

    fn path(text: &str, joints: usize) -> Path {
        path_in(text, std::path::Path::new("."), joints).unwrap()
    }

    /// The error of `text`, asserting the field and that the message contains `says`.
    fn fails(text: &str, joints: usize, field: &str, says: &str) -> InputError {
        fails_in(text, std::path::Path::new("."), joints, field, says)
    }

    fn fails_in(
        text: &str,
        dir: &std::path::Path,
        joints: usize,
        field: &str,
        says: &str,
    ) -> InputError {
        let e = path_in(text, dir, joints).unwrap_err();
        assert_eq!(e.field, field, "{e}");
        assert!(e.message.contains(says), "{e}");
        assert!(!e.to_string().contains('\n'), "{e}");
        e
    }

    type Eval = (Vec<f64>, Vec<f64>, Vec<f64>);

    fn eval(p: &Path, t: f64, joints: usize) -> Eval {
        let (mut a, mut b, mut c) = (vec![9.0; joints], vec![9.0; joints], vec![9.0; joints]);
        p.evaluate(t, &mut a, &mut b, &mut c);
        (a, b, c)
    }

    /// θ̇ and θ̈ against central differences of θ and θ̇ at each of `times`.
    fn derivatives_match(p: &Path, joints: usize, times: &[f64], tol: f64) {
        let h = 1e-5;
        for &t in times {
            let (_, v, a) = eval(p, t, joints);
            let (pp, vp, _) = eval(p, t + h, joints);
            let (pm, vm, _) = eval(p, t - h, joints);
            for i in 0..joints {
                let dv = (pp[i] - pm[i]) / (2.0 * h);
                let da = (vp[i] - vm[i]) / (2.0 * h);
                assert!(
                    (dv - v[i]).abs() < tol * (1.0 + v[i].abs()),
                    "t={t} j={i}: {dv} vs {}",
                    v[i]
                );
                assert!(
                    (da - a[i]).abs() < tol * (1.0 + a[i].abs()),
                    "t={t} j={i}: {da} vs {}",
                    a[i]
                );
            }
        }
    }

    /// Left limit (segment k−1 at its end) and value (segment k) at knot k, for every knot.
    fn knot_limits(p: &Path, joints: usize) -> Vec<(Eval, Eval)> {
        let times = match p {
            Path::Points(s) => &s.times,
            Path::Spline(s) => &s.times,
            _ => unreachable!(),
        };
        let mut out = Vec::new();
        for (k, &t) in times.iter().enumerate().take(times.len() - 1).skip(1) {
            let mut left = (vec![0.0; joints], vec![0.0; joints], vec![0.0; joints]);
            match p {
                Path::Points(s) => s.on_segment(k - 1, t, &mut left.0, &mut left.1, &mut left.2),
                Path::Spline(s) => s.on_segment(k - 1, t, &mut left.0, &mut left.1, &mut left.2),
                _ => unreachable!(),
            }
            out.push((left, eval(p, t, joints)));
        }
        out
    }

    fn continuous(p: &Path, joints: usize, tol: f64) {
        for (left, right) in knot_limits(p, joints) {
            for i in 0..joints {
                assert!((left.0[i] - right.0[i]).abs() < tol, "{left:?} {right:?}");
                assert!((left.1[i] - right.1[i]).abs() < tol, "{left:?} {right:?}");
                assert!((left.2[i] - right.2[i]).abs() < tol, "{left:?} {right:?}");
            }
        }
    }

    const POINTS: &str = "[path]\nkind = \"points\"\ntimes = [0.5, 1.5, 2.0, 4.0, 4.3]\n\
        positions = [[0.0, 1.0], [1.0, -0.5], [0.2, 0.3], [-1.0, 2.0], [-0.5, 2.0]]\n";

    #[test]
    fn paper_kind_is_paper_path_bit_for_bit() {
        let p = path("[path]\nkind = \"paper\"\n", 2);
        assert_eq!(p, Path::default());
        assert_eq!(p.joints(), None);
        for t in [0.0, 0.7, 3.1, 9.9, 123.456, -2.0, 1e5] {
            let (q, v, a) = paper_path(t);
            let (p2, v2, a2) = eval(&p, t, 2);
            for i in 0..2 {
                assert_eq!(p2[i].to_bits(), q[i].to_bits());
                assert_eq!(v2[i].to_bits(), v[i].to_bits());
                assert_eq!(a2[i].to_bits(), a[i].to_bits());
            }
            let (p4, v4, a4) = eval(&p, t, 4);
            assert_eq!((&p4[..2], &v4[..2], &a4[..2]), (&p2[..], &v2[..], &a2[..]));
            assert_eq!(
                (&p4[2..], &v4[2..], &a4[2..]),
                (&[0.0; 2][..], &[0.0; 2][..], &[0.0; 2][..])
            );
            assert_eq!(eval(&p, t, 1).0[0].to_bits(), q[0].to_bits());
        }
        derivatives_match(&p, 2, &[0.0, 0.7, 3.1], 1e-8);
    }

    #[test]
    fn sinusoid_is_its_formula_with_exact_derivatives() {
        let text = "[path]\nkind = \"sinusoid\"\noffset = [0.1, -0.2, 0.0]\n\
            amplitude = [1.0, 0.5, 0.0]\nfrequency = [0.1, 2.0, 0.0]\nphase = [0.3, 0.0, 1.0]\n";
        let p = path(text, 3);
        assert_eq!(p.joints(), Some(3));
        let (th, _, _) = eval(&p, 0.8, 3);
        let want = 0.1 + (std::f64::consts::TAU * 0.1 * 0.8 + 0.3).sin();
        assert_eq!(th[0], want);
        assert_eq!(th[2], 0.0);
        derivatives_match(&p, 3, &[0.0, 0.37, 1.2, 7.9], 1e-8);
        // Offset and phase default to zero.
        let p = path(
            "[path]\nkind = \"sinusoid\"\namplitude = [2.0]\nfrequency = [0.25]\n",
            1,
        );
        assert_eq!(
            eval(&p, 1.0, 1).0[0],
            2.0 * (std::f64::consts::TAU * 0.25).sin()
        );
        // A longer output than the path is zero past its joints.
        assert_eq!(eval(&p, 1.0, 3).1[1..], [0.0, 0.0]);
    }

    #[test]
    fn points_hit_via_points_and_are_c2_for_both_rules() {
        let times = [0.5, 1.5, 2.0, 4.0, 4.3];
        let rows = [
            [0.0, 1.0],
            [1.0, -0.5],
            [0.2, 0.3],
            [-1.0, 2.0],
            [-0.5, 2.0],
        ];
        for rule in [
            "",
            "segments = \"quintic\"\n",
            "segments = \"minimum-jerk\"\n",
        ] {
            let p = path(&format!("{POINTS}{rule}"), 2);
            assert_eq!(p.joints(), Some(2));
            for (t, row) in times.iter().zip(rows) {
                assert_eq!(eval(&p, *t, 2).0, row.to_vec());
            }
            continuous(&p, 2, 1e-9);
            let inside: Vec<f64> = (0..60)
                .map(|k| 0.5 + 3.8 * (k as f64 + 0.5) / 60.0)
                .collect();
            derivatives_match(&p, 2, &inside, 1e-5);
            // Rest at the ends and held outside: value, zero rate and acceleration.
            for (t, row) in [
                (0.0, rows[0]),
                (0.5 - 1e-12, rows[0]),
                (4.3, rows[4]),
                (9.0, rows[4]),
            ] {
                assert_eq!(eval(&p, t, 2), (row.to_vec(), vec![0.0; 2], vec![0.0; 2]));
            }
            let Path::Points(s) = &p else { unreachable!() };
            let mut end = (vec![0.0; 2], vec![0.0; 2], vec![0.0; 2]);
            s.on_segment(3, 4.3, &mut end.0, &mut end.1, &mut end.2);
            for (i, want) in rows[4].iter().enumerate() {
                assert!((end.0[i] - want).abs() < 1e-12);
                assert!(end.1[i].abs() < 1e-9 && end.2[i].abs() < 1e-9, "{end:?}");
            }
        }
    }

    #[test]
    fn minimum_jerk_rests_at_every_via_point() {
        let p = path(&format!("{POINTS}segments = \"minimum-jerk\"\n"), 2);
        for t in [0.5, 1.5, 2.0, 4.0] {
            let (_, v, a) = eval(&p, t, 2);
            assert_eq!((v, a), (vec![0.0; 2], vec![0.0; 2]));
        }
        // Each segment is θk + Δ(10s³ − 15s⁴ + 6s⁵): halfway is the mean of its ends.
        let (th, _, _) = eval(&p, 1.0, 2);
        assert!((th[0] - 0.5).abs() < 1e-15 && (th[1] - 0.25).abs() < 1e-15);
    }

    #[test]
    fn quintic_passes_through_on_the_rest_ended_cubic_spline() {
        let text = "[path]\nkind = \"points\"\ntimes = [0.0, 1.0, 2.5, 3.0, 5.0]\n\
            positions = [[0.0], [1.0], [2.0], [3.0], [4.0]]\n";
        let p = path(text, 1);
        let Path::Points(s) = &p else { unreachable!() };
        // Moving through the interior via-points, not stopping there.
        for t in [1.0, 2.5, 3.0] {
            assert!(eval(&p, t, 1).1[0] > 0.1);
        }
        // Interior segments are the cubic spline's: no s⁴, s⁵ terms.
        for c in &s.coefficients[1..3] {
            assert!(c[4].abs() < 1e-12 && c[5].abs() < 1e-12, "{c:?}");
        }
        // The rates and accelerations at the interior points are the cubic spline's with zero
        // end slopes, checked against a direct solve of its conditions on the first segment.
        let m = second_derivatives(&s.times, &[0.0, 1.0, 2.0, 3.0, 4.0], 1, End::Rest);
        assert!((eval(&p, 1.0, 1).2[0] - m[1]).abs() < 1e-12);
        let slope0 = 1.0 / 1.0 - 1.0 * (2.0 * m[0] + m[1]) / 6.0;
        assert!(slope0.abs() < 1e-12);
        // Two via-points: both rules give the same rest-to-rest segment.
        let two = "[path]\nkind = \"points\"\ntimes = [0.0, 2.0]\npositions = [[0.0], [1.0]]\n";
        let mj = path(&format!("{two}segments = \"minimum-jerk\"\n"), 1);
        assert_eq!(eval(&path(two, 1), 0.7, 1), eval(&mj, 0.7, 1));
    }

    /// A fresh directory under the system's temporary one, removed when dropped (the runtime
    /// crate has no tempfile dependency).
    struct TempDir(std::path::PathBuf);

    impl TempDir {
        fn new() -> TempDir {
            static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
            let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let dir = std::env::temp_dir().join(format!("flexarm-path-{}-{k}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            TempDir(dir)
        }

        fn path(&self) -> &std::path::Path {
            &self.0
        }
    }

    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    /// A CSV file `name` with `text` in a fresh directory.
    fn csv_dir(name: &str, text: &[u8]) -> TempDir {
        let dir = TempDir::new();
        std::fs::write(dir.path().join(name), text).unwrap();
        dir
    }

    const CSV_PATH: &str = "[path]\nkind = \"csv\"\nfile = \"p.csv\"\n";

    #[test]
    fn spline_hits_knots_is_c2_and_has_exact_derivatives() {
        let csv =
            "t,shoulder,elbow\n0,0.0,1.0\n0.4,0.3,0.8\n1.0,-0.2,0.5\n1.1,0.0,0.55\n2.5,1.0,-1.0\n";
        let dir = csv_dir("p.csv", csv.as_bytes());
        let p = path_in(CSV_PATH, dir.path(), 2).unwrap();
        assert_eq!(p.joints(), Some(2));
        for row in csv.lines().skip(1) {
            let v: Vec<f64> = row.split(',').map(|c| c.parse().unwrap()).collect();
            assert_eq!(eval(&p, v[0], 2).0, v[1..].to_vec());
        }
        continuous(&p, 2, 1e-9);
        let inside: Vec<f64> = (0..50).map(|k| 2.5 * (k as f64 + 0.5) / 50.0).collect();
        derivatives_match(&p, 2, &inside, 1e-5);
        // Natural ends: zero acceleration at the first and last knots.
        let Path::Spline(s) = &p else { unreachable!() };
        let mut end = (vec![0.0; 2], vec![0.0; 2], vec![0.0; 2]);
        s.on_segment(3, 2.5, &mut end.0, &mut end.1, &mut end.2);
        assert!(end.2.iter().all(|a| a.abs() < 1e-12), "{end:?}");
        assert_eq!(eval(&p, 0.0, 2).2, vec![0.0; 2]);
        // Held outside the samples, at rest.
        assert_eq!(
            eval(&p, -1.0, 2),
            (vec![0.0, 1.0], vec![0.0; 2], vec![0.0; 2])
        );
        assert_eq!(
            eval(&p, 2.5, 2),
            (vec![1.0, -1.0], vec![0.0; 2], vec![0.0; 2])
        );
        assert_eq!(
            eval(&p, 1e9, 2),
            (vec![1.0, -1.0], vec![0.0; 2], vec![0.0; 2])
        );
        assert_eq!(eval(&p, f64::NAN, 2).0, vec![1.0, -1.0]);
    }

    #[test]
    fn natural_spline_reproduces_a_straight_line() {
        // Unequal knots, CRLF line ends, a byte-order mark and a blank line are all accepted.
        let line = |t: f64| (0.75 - 1.25 * t, 2.0 + 0.5 * t);
        let knots = [0.0, 0.1, 0.35, 1.0, 1.05, 2.0, 3.7];
        let mut csv = "\u{feff}t, a ,b\r\n".to_string();
        for t in knots {
            let (a, b) = line(t);
            csv += &format!("{t},{a:?},{b:?}\r\n");
        }
        csv += "\n";
        let dir = csv_dir("p.csv", csv.as_bytes());
        let p = path_in(CSV_PATH, dir.path(), 2).unwrap();
        for k in 0..=370 {
            let t = k as f64 / 100.0;
            let (th, v, a) = eval(&p, t, 2);
            if t >= 3.7 {
                continue;
            }
            let (a0, b0) = line(t);
            assert!(
                (th[0] - a0).abs() < 1e-12 && (th[1] - b0).abs() < 1e-12,
                "t={t}"
            );
            assert!(
                (v[0] + 1.25).abs() < 1e-12 && (v[1] - 0.5).abs() < 1e-12,
                "t={t}"
            );
            assert!(a[0].abs() < 1e-12 && a[1].abs() < 1e-12, "t={t}");
        }
        // Two rows: the straight line between them.
        let dir = csv_dir("p.csv", b"t,x\n1,0\n3,4\n");
        let p = path_in(CSV_PATH, dir.path(), 1).unwrap();
        assert_eq!(eval(&p, 2.0, 1), (vec![2.0], vec![2.0], vec![0.0]));
    }

    #[test]
    fn sinusoid_errors_name_the_field() {
        let head = "[path]\nkind = \"sinusoid\"\n";
        let e = fails(
            &format!("{head}amplitude = [1.0]\nfrequency = [0.1, 0.1]\n"),
            2,
            "path.amplitude",
            "needs 2 values (one per joint), got 1",
        );
        assert_eq!(e.line, Some(3));
        for (field, body) in [
            (
                "path.offset",
                "offset = [0.0]\namplitude = [1.0, 1.0]\nfrequency = [0.1, 0.1]\n",
            ),
            (
                "path.frequency",
                "amplitude = [1.0, 1.0]\nfrequency = [0.1]\n",
            ),
            (
                "path.phase",
                "amplitude = [1.0, 1.0]\nfrequency = [0.1, 0.1]\nphase = [0.0, 0.0, 0.0]\n",
            ),
        ] {
            fails(
                &format!("{head}{body}"),
                2,
                field,
                "needs 2 values (one per joint), got",
            );
        }
        let angle = "must be a finite angle within ±1e6 rad, got";
        fails(
            &format!("{head}amplitude = [1.0, nan]\nfrequency = [0.1, 0.1]\n"),
            2,
            "path.amplitude[1]",
            &format!("{angle} NaN"),
        );
        fails(
            &format!("{head}offset = [2e6]\namplitude = [1.0]\nfrequency = [0.1]\n"),
            1,
            "path.offset[0]",
            &format!("{angle} 2000000"),
        );
        let freq = "must be a frequency in [0, 1e6] Hz, got";
        for (f, got) in [("-0.5", "-0.5"), ("inf", "inf"), ("2e6", "2000000")] {
            fails(
                &format!("{head}amplitude = [1.0, 1.0]\nfrequency = [0.1, {f}]\n"),
                2,
                "path.frequency[1]",
                &format!("{freq} {got}"),
            );
        }
        fails(
            &format!("{head}amplitude = [1.0]\nfrequency = [0.1]\nphase = [-inf]\n"),
            1,
            "path.phase[0]",
            "must be a finite phase in rad, got -inf",
        );
    }

    #[test]
    fn points_errors_name_the_field() {
        let head = "[path]\nkind = \"points\"\n";
        let p = |times: &str, positions: &str| {
            format!("{head}times = {times}\npositions = {positions}\n")
        };
        fails(
            &p("[0.0]", "[[0.0]]"),
            1,
            "path.times",
            "needs at least 2 via-points, got 1",
        );
        let time = "must be a time in [0, 1e9] s, got";
        fails(
            &p("[-1.0, 1.0]", "[[0.0], [1.0]]"),
            1,
            "path.times[0]",
            &format!("{time} -1"),
        );
        fails(
            &p("[0.0, nan]", "[[0.0], [1.0]]"),
            1,
            "path.times[1]",
            &format!("{time} NaN"),
        );
        fails(
            &p("[0.0, 2e9]", "[[0.0], [1.0]]"),
            1,
            "path.times[1]",
            &format!("{time} 2000000000"),
        );
        let e = fails(
            &p("[0.0, 1.0, 1.0]", "[[0.0], [1.0], [2.0]]"),
            1,
            "path.times[2]",
            "must be at least 1e-9 s after path.times[1] = 1 (times increase strictly), got 1",
        );
        assert_eq!(e.line, Some(3));
        fails(
            &p("[0.0, 1.0, 1.0000000000001]", "[[0.0], [1.0], [2.0]]"),
            1,
            "path.times[2]",
            "must be at least 1e-9 s after path.times[1] = 1",
        );
        fails(
            &p("[2.0, 1.0]", "[[0.0], [1.0]]"),
            1,
            "path.times[1]",
            "must be at least 1e-9 s after path.times[0] = 2",
        );
        fails(
            &p("[0.0, 1.0]", "[[0.0], [1.0], [2.0]]"),
            1,
            "path.positions",
            "needs 2 rows (one per entry of path.times), got 3",
        );
        let e = fails(
            &format!("{head}times = [0.0, 1.0]\npositions = [\n  [0.0, 1.0],\n  [1.0],\n]\n"),
            2,
            "path.positions[1]",
            "needs 2 values (one per joint), got 1",
        );
        assert_eq!(e.line, Some(6));
        fails(
            &p("[0.0, 1.0]", "[[0.0, 1.0], [1.0, inf]]"),
            2,
            "path.positions[1][1]",
            "must be a finite angle within ±1e6 rad, got inf",
        );
        fails(
            &p("[0.0, 1.0]", "[[0.0], [1.0]]")
                .replace("positions", "segments = \"linear\"\npositions"),
            1,
            "path.segments",
            "must be \"quintic\" or \"minimum-jerk\", got \"linear\"",
        );
        // Too many via-points, checked before anything else is looked at.
        let raw = RawPath::Points {
            times: vec![0.0; MAX_POINTS + 1],
            positions: vec![],
            segments: None,
        };
        let src = Source {
            file: "s.toml",
            text: "",
        };
        let e = Path::from_raw(&raw, &src, std::path::Path::new("."), 1).unwrap_err();
        assert_eq!(e.field, "path.times");
        assert_eq!(e.message, "has 1000001 via-points; at most 1000000");
    }

    #[test]
    fn table_errors_name_the_field() {
        // serde reads a tagged table whole, so unknown keys and bad types are named at `path`.
        fails(
            "[path]\nkind = \"paper\"\namplitude = [1.0]\n",
            2,
            "path",
            "unknown field `amplitude`",
        );
        fails(
            "[path]\nkind = \"spline\"\n",
            2,
            "path.kind",
            "unknown variant `spline`, expected one of `paper`, `sinusoid`, `points`, `csv`",
        );
        fails(
            "[path]\nkind = \"points\"\ntimes = [0.0, 1.0]\n",
            1,
            "path.positions",
            "missing field `positions`",
        );
        fails(
            "[path]\nkind = \"points\"\ntimes = [0.0, \"1\"]\npositions = [[0.0], [1.0]]\n",
            1,
            "path",
            "invalid type: string \"1\", expected f64",
        );
        fails(
            "[path]\nkind = \"csv\"\nfile = \"p.csv\"\nrows = 3\n",
            1,
            "path",
            "unknown field `rows`, expected `file`",
        );
    }

    #[test]
    fn csv_file_errors_name_the_field_in_the_scenario() {
        let dir = TempDir::new();
        let e = fails_in(CSV_PATH, dir.path(), 1, "path.file", "cannot read ");
        assert!(
            e.message.contains("p.csv: No such file or directory"),
            "{e}"
        );
        assert_eq!((e.file.as_str(), e.line), ("s.toml", Some(3)));
        std::fs::create_dir(dir.path().join("p.csv")).unwrap();
        fails_in(CSV_PATH, dir.path(), 1, "path.file", "Is a directory");
        let dir = csv_dir("p.csv", b"t,x\n0,\xff\n");
        fails_in(
            CSV_PATH,
            dir.path(),
            1,
            "path.file",
            "stream did not contain valid UTF-8",
        );
        let dir = csv_dir("p.csv", b"t,x\n0,0\n1,1\n");
        let big = dir.path().join("p.csv");
        assert_eq!(
            read_limited(&big, 11).unwrap_err(),
            "larger than 11 bytes, the most accepted"
        );
        assert!(read_limited(&big, 12).is_ok());
    }

    /// The error of CSV `text` for `joints` joints, asserting the field, line and message.
    fn csv_fails(text: &str, joints: usize, field: &str, line: Option<usize>, says: &str) {
        let dir = csv_dir("p.csv", text.as_bytes());
        let e = fails_in(CSV_PATH, dir.path(), joints, field, says);
        assert_eq!(e.line, line, "{e}");
        assert_eq!(e.file, dir.path().join("p.csv").display().to_string());
    }

    #[test]
    fn csv_content_errors_name_the_file_line_and_column() {
        csv_fails(
            "",
            1,
            "<csv>",
            None,
            "is empty; the header is t,<one name per joint>, then at least 2 rows",
        );
        csv_fails("\n  \n", 1, "<csv>", None, "is empty");
        csv_fails(
            "0,1\n1,2\n",
            1,
            "<header>",
            Some(1),
            "first column must be named t (the header is t,<one name per joint>), got \"0\"",
        );
        csv_fails(
            "t,a\n0,1\n1,2\n",
            2,
            "<header>",
            Some(1),
            "needs 3 columns (t and one per joint), got 2",
        );
        csv_fails(
            "t,a,\n0,1,2\n1,2,3\n",
            2,
            "<header>",
            Some(1),
            "column 3 has no name",
        );
        csv_fails(
            "t,a,a\n0,1,2\n1,2,3\n",
            2,
            "<header>",
            Some(1),
            "column names must differ; \"a\" appears twice",
        );
        csv_fails(
            "t,a,b\n0,1,2\n1,2\n",
            2,
            "<row>",
            Some(3),
            "needs 3 cells (t and one per joint, as the header), got 2",
        );
        csv_fails(
            "t,a,b\n0,1,2\n\n1,2,x\n",
            2,
            "b",
            Some(4),
            "must be a number, got \"x\"",
        );
        csv_fails(
            "t,a,b\n0,1,2\n1,,3\n",
            2,
            "a",
            Some(3),
            "must be a number, got \"\"",
        );
        csv_fails(
            "t,a\n0,1\n1,NaN\n",
            1,
            "a",
            Some(3),
            "must be a finite angle within ±1e6 rad, got NaN",
        );
        csv_fails(
            "t,a\n0,1\n1,-2e6\n",
            1,
            "a",
            Some(3),
            "must be a finite angle within ±1e6 rad, got -2000000",
        );
        csv_fails(
            "t,a\n-0.5,1\n1,2\n",
            1,
            "t",
            Some(2),
            "must be a time in [0, 1e9] s, got -0.5",
        );
        csv_fails(
            "t,a\n0,1\ninf,2\n",
            1,
            "t",
            Some(3),
            "must be a time in [0, 1e9] s, got inf",
        );
        csv_fails(
            "t,a\n0,1\n2,2\n1.5,3\n",
            1,
            "t",
            Some(4),
            "must be at least 1e-9 s after the previous row's t = 2 (times increase strictly), got 1.5",
        );
        csv_fails(
            "t,a\n0,1\n",
            1,
            "<csv>",
            None,
            "needs at least 2 rows after the header (a spline needs 2 points), got 1",
        );
        let e = parse_csv("t,a\n0,1\n1,2\n2,3\n3,4\n", "p.csv", 1, 3).unwrap_err();
        assert_eq!((e.field.as_str(), e.line), ("<csv>", Some(5)));
        assert_eq!(e.message, "has more than 3 rows; at most 3");
        assert!(parse_csv("t,a\n0,1\n1,2\n2,3\n", "p.csv", 1, 3).is_ok());
    }
}
