//! The recursion over many joint states: rows in (CSV or JSON lines, see [`rows`]), one
//! output row per input row, in order.
//!
//! Every row runs the same [`inverse_dynamics`] as `nelab trace`, so τ is bitwise the same.
//! Rows are read in chunks of [`CHUNK`] lines and each chunk is shared across cores (rayon),
//! so memory stays constant for any length and the output keeps the input's order.
//!
//! The parts of τ = M(q) q̈ + V(q, q̇) + G(q) (the notes' terms) come from the same recursion:
//! M q̈ with q̇ = 0, no gravity and no tip load; V with q̈ = 0, no gravity, no tip load;
//! G with q̇ = q̈ = 0 and no tip load. With a tip load, τ − (M q̈ + V + G) is the load's share.

pub mod rows;

use crate::dynamics::{JointState, Value};
use crate::dynamics::{Quantity, Robot, Trace, Workspace, inverse_dynamics, trace};
use nalgebra::Vector3;
use rayon::prelude::*;
use rows::{CsvLayout, Format, Row, RowError, json_row};
use std::io::{self, BufRead, Write};

/// Lines read before the work is shared out; rows in flight never exceed it.
pub const CHUNK: usize = 16384;
/// Lines one task computes.
const TASK: usize = 256;

/// What each output row carries besides the time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Columns {
    /// τ₁ … τₙ.
    Tau,
    /// τ, then the M q̈, V and G parts.
    Split,
    /// τ, then every trace quantity of every link (the fields of `trace --format json`).
    All,
}

/// How a batch runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    pub columns: Columns,
    /// The input's format; `None` detects it from the first line.
    pub input: Option<Format>,
    /// The output's format; `None` writes the input's.
    pub output: Option<Format>,
    /// Threads: 0 for every core, 1 for none but the caller's.
    pub jobs: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options { columns: Columns::Tau, input: None, output: None, jobs: 0 }
    }
}

/// Why a batch stopped.
#[derive(Debug)]
pub enum BatchError {
    /// A row (or the header) that cannot be read.
    Row(RowError),
    /// Reading the input or writing the output failed.
    Io(io::Error),
}

impl From<io::Error> for BatchError {
    fn from(e: io::Error) -> Self {
        BatchError::Io(e)
    }
}

/// The parts M q̈, V, G of τ.
#[derive(Clone, Debug, PartialEq)]
pub struct Parts {
    pub m_qdd: Vec<f64>,
    pub v: Vec<f64>,
    pub g: Vec<f64>,
}

/// The two arms the parts are computed on: without gravity and tip load, and without tip load.
#[derive(Clone, Debug)]
pub struct Splitter {
    inertial: Robot<f64>,
    gravitational: Robot<f64>,
}

impl Splitter {
    pub fn new(robot: &Robot<f64>) -> Splitter {
        let mut gravitational = robot.clone();
        gravitational.tip = Default::default();
        let mut inertial = gravitational.clone();
        inertial.gravity = Vector3::zeros();
        Splitter { inertial, gravitational }
    }

    /// M q̈, V and G at `state`, by three runs of the recursion.
    ///
    /// # Examples
    /// ```
    /// use nelab::batch::Splitter;
    /// use nelab::dynamics::{JointState, tau};
    /// let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
    /// let state = JointState { q: vec![0.3, 0.5], qd: vec![1.0, -2.0], qdd: vec![0.5, 0.1] };
    /// let parts = Splitter::new(&robot).split(&state);
    /// let total = tau(&robot, &state);
    /// for i in 0..2 {
    ///     let sum = parts.m_qdd[i] + parts.v[i] + parts.g[i];
    ///     assert!((sum - total[i]).abs() < 1e-12);
    /// }
    /// ```
    pub fn split(&self, state: &JointState<f64>) -> Parts {
        let mut ws = Workspace::new(state.q.len());
        self.split_with(state, &mut ws)
    }

    fn split_with(&self, state: &JointState<f64>, ws: &mut Workspace<f64>) -> Parts {
        let n = state.q.len();
        let zeros = vec![0.0; n];
        let mut run = |robot: &Robot<f64>, qd: &[f64], qdd: &[f64]| {
            let s = JointState { q: state.q.clone(), qd: qd.to_vec(), qdd: qdd.to_vec() };
            inverse_dynamics(robot, &s, ws, &mut ()).to_vec()
        };
        Parts {
            m_qdd: run(&self.inertial, &zeros, &state.qdd),
            v: run(&self.inertial, &state.qd, &zeros),
            g: run(&self.gravitational, &zeros, &zeros),
        }
    }
}

/// τ and its parts at one instant of a trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub tau: Vec<f64>,
    pub parts: Parts,
}

/// τ(t) and its parts M q̈, V, G at `steps` evenly spaced instants of `path` (both ends included).
///
/// # Examples
/// ```
/// use nelab::batch::profile;
/// use nelab::dynamics::Quintic;
/// let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
/// let path = Quintic::new(vec![0.0, 0.0], vec![1.0, 0.5], 2.0).unwrap();
/// let samples = profile(&robot, &path, 21);
/// assert_eq!(samples.len(), 21);
/// // At rest at both ends: τ is the gravity part alone.
/// assert_eq!(samples[20].tau, samples[20].parts.g);
/// ```
pub fn profile(robot: &Robot<f64>, path: &crate::dynamics::Quintic, steps: usize) -> Vec<Sample> {
    let splitter = Splitter::new(robot);
    let mut ws = Workspace::new(robot.dof());
    path.samples(steps)
        .map(|(t, state)| {
            let parts = splitter.split_with(&state, &mut ws);
            Sample { t, tau: inverse_dynamics(robot, &state, &mut ws, &mut ()).to_vec(), parts }
        })
        .collect()
}

/// The per-link fields of `trace --format json`, in its order: `R`, `p`, then the quantities.
pub const LINK_FIELDS: [&str; 10] = ["R", "p", "w", "wd", "vd", "vcd", "F", "N", "f", "n"];

/// A trace's per-link field as numbers: `R` row by row (9), `p` and the vectors (3), `tau` (1).
pub fn link_field(trace: &Trace<f64>, link: usize, key: &str) -> Option<Vec<f64>> {
    let (r, p) = trace.geometry.get(link - 1)?;
    match key {
        "R" => Some((0..3).flat_map(|row| (0..3).map(move |c| r[(row, c)])).collect()),
        "p" => Some(p.iter().copied().collect()),
        _ => {
            let quantity = Quantity::ALL.into_iter().find(|q| q.json_key() == key)?;
            match &trace.find(quantity, link)?.value {
                Value::Vector(v) => Some(v.iter().copied().collect()),
                Value::Scalar(x) => Some(vec![*x]),
            }
        }
    }
}

/// The CSV column of component `k` of a link field: `w2_x`, `R1_23`, `tau3`.
pub fn csv_column(key: &str, link: usize, k: usize) -> String {
    match key {
        "R" => format!("R{link}_{}{}", k / 3 + 1, k % 3 + 1),
        "tau" => format!("tau{link}"),
        _ => format!("{key}{link}_{}", ["x", "y", "z"][k]),
    }
}

/// How many numbers a link field holds: `R` 9, `tau` 1, the vectors 3.
pub fn components(key: &str) -> usize {
    match key {
        "R" => 9,
        "tau" => 1,
        _ => 3,
    }
}

/// The CSV header of the output.
pub fn header(n: usize, columns: Columns, time: bool) -> String {
    let mut names: Vec<String> = time.then(|| "t".to_string()).into_iter().collect();
    let joints = |prefix: &'static str| (1..=n).map(move |i| format!("{prefix}{i}"));
    names.extend(joints("tau"));
    match columns {
        Columns::Tau => {}
        Columns::Split => names.extend(joints("Mqdd").chain(joints("V")).chain(joints("G"))),
        Columns::All => {
            for i in 1..=n {
                for key in LINK_FIELDS {
                    names.extend((0..components(key)).map(|k| csv_column(key, i, k)));
                }
            }
        }
    }
    names.join(",")
}

/// What one row computes.
struct Outcome<'a> {
    tau: &'a [f64],
    parts: Option<Parts>,
    trace: Option<Trace<f64>>,
}

/// x as the shortest decimal that reads back as the same double (`1e-5`, `0.5`).
fn number(out: &mut Vec<u8>, x: f64) {
    if x.is_finite() {
        let _ = serde_json::to_writer(&mut *out, &x);
    } else {
        let _ = write!(out, "{x:?}");
    }
}

/// The recursion with the reusable parts of a batch.
struct Engine<'r> {
    robot: &'r Robot<f64>,
    splitter: Option<Splitter>,
    columns: Columns,
    n: usize,
}

impl Engine<'_> {
    fn compute<'w>(&self, state: &JointState<f64>, ws: &'w mut Workspace<f64>) -> Outcome<'w> {
        let parts = self.splitter.as_ref().map(|s| s.split_with(state, ws));
        let trace = (self.columns == Columns::All).then(|| trace(self.robot, state));
        Outcome { tau: inverse_dynamics(self.robot, state, ws, &mut ()), parts, trace }
    }

    fn write_csv(&self, t: Option<f64>, o: &Outcome, out: &mut Vec<u8>) {
        let mut first = true;
        let mut put = |out: &mut Vec<u8>, x: f64| {
            if !first {
                out.push(b',');
            }
            first = false;
            number(out, x);
        };
        if let Some(t) = t {
            put(out, t);
        }
        o.tau.iter().for_each(|x| put(out, *x));
        if let Some(p) = &o.parts {
            p.m_qdd.iter().chain(&p.v).chain(&p.g).for_each(|x| put(out, *x));
        }
        if let Some(trace) = &o.trace {
            for i in 1..=self.n {
                for key in LINK_FIELDS {
                    link_field(trace, i, key).unwrap_or_default().into_iter().for_each(|x| put(out, x));
                }
            }
        }
        out.push(b'\n');
    }

    fn write_json(&self, t: Option<f64>, o: &Outcome, out: &mut Vec<u8>) {
        let mut object = serde_json::Map::new();
        if let Some(t) = t {
            object.insert("t".into(), t.into());
        }
        object.insert("tau".into(), o.tau.into());
        if let Some(p) = &o.parts {
            object.insert("Mqdd".into(), p.m_qdd.as_slice().into());
            object.insert("V".into(), p.v.as_slice().into());
            object.insert("G".into(), p.g.as_slice().into());
        }
        if let Some(trace) = &o.trace {
            object.insert("links".into(), links_json(self.robot, trace));
        }
        let _ = serde_json::to_writer(&mut *out, &object);
        out.push(b'\n');
    }
}

/// The `links` array of `trace --format json`: per link `i`, `joint`, `R`, `p`, the quantities, `tau`.
pub fn links_json(robot: &Robot<f64>, trace: &Trace<f64>) -> serde_json::Value {
    use serde_json::json;
    let links = robot.links.iter().enumerate().map(|(k, link)| {
        let i = k + 1;
        let mut entry = serde_json::Map::new();
        entry.insert("i".into(), json!(i));
        entry.insert("joint".into(), json!(link.joint.word()));
        for key in LINK_FIELDS.into_iter().chain(["tau"]) {
            let v = link_field(trace, i, key).unwrap_or_default();
            let value = match key {
                "R" => json!(v.chunks(3).collect::<Vec<_>>()),
                "tau" => json!(v.first()),
                _ => json!(v),
            };
            entry.insert(key.into(), value);
        }
        serde_json::Value::Object(entry)
    });
    serde_json::Value::Array(links.collect())
}

/// How a line is read, once the header (if any) is known.
enum Reader {
    Csv(CsvLayout),
    Json(usize),
}

impl Reader {
    fn row(&self, text: &str, line: usize) -> Result<Row, RowError> {
        match self {
            Reader::Csv(layout) => layout.row(text, line),
            Reader::Json(n) => json_row(text, line, *n),
        }
    }
}

/// Up to [`CHUNK`] lines of the input: their text and 1-based line numbers.
#[derive(Default)]
struct Chunk {
    text: String,
    /// (line number, byte range in `text`), blank lines left out.
    lines: Vec<(usize, std::ops::Range<usize>)>,
}

impl Chunk {
    /// Reads the next lines after line `*line`; whether the input has more.
    fn fill(&mut self, input: &mut impl BufRead, line: &mut usize, limit: usize) -> Result<bool, BatchError> {
        self.text.clear();
        self.lines.clear();
        let mut bytes = Vec::new();
        while self.lines.len() < limit {
            bytes.clear();
            if input.read_until(b'\n', &mut bytes)? == 0 {
                return Ok(false);
            }
            *line += 1;
            let text = std::str::from_utf8(&bytes)
                .map_err(|e| BatchError::Row(RowError::new(*line, e.valid_up_to() + 1, "not UTF-8 text")))?;
            let text = text.trim_end_matches(['\n', '\r']);
            if text.trim().is_empty() {
                continue;
            }
            let start = self.text.len();
            self.text.push_str(text);
            self.lines.push((*line, start..self.text.len()));
        }
        Ok(true)
    }
}

/// Runs the recursion on every row of `input` and writes one line per row to `output`;
/// `progress` hears the number of rows done after each chunk. Returns the number of rows.
///
/// The output starts with a CSV header (`t` if the input has it, then `tau1…`, then the
/// parts or fields asked for); JSON lines carry the same names (`t`, `tau`, `Mqdd`, `V`,
/// `G`, `links`). A bad row stops the batch; what was written before it stays written.
///
/// # Errors
/// A malformed header or row (line and column), or an I/O error.
///
/// # Examples
/// ```
/// use nelab::batch::{Options, batch};
/// let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
/// let input = "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0.5,0.1,0,0,0,0\n0.1,0.6,0.2,1,1,0,0\n";
/// let mut out = Vec::new();
/// let rows = batch(&robot, input.as_bytes(), &mut out, &Options::default(), &mut |_| {}).unwrap();
/// assert_eq!(rows, 2);
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.starts_with("t,tau1,tau2\n0.0,"));
/// ```
pub fn batch(
    robot: &Robot<f64>,
    mut input: impl BufRead + Send,
    mut output: impl Write,
    options: &Options,
    progress: &mut dyn FnMut(usize),
) -> Result<usize, BatchError> {
    let n = robot.dof();
    let mut line = 0;
    let mut chunk = Chunk::default();
    let mut more = chunk.fill(&mut input, &mut line, 1)?;
    let Some((first_line, range)) = chunk.lines.first().cloned() else {
        return Ok(0);
    };
    let first = &chunk.text[range];
    let format = options.input.unwrap_or_else(|| Format::detect(first));
    let out_format = options.output.unwrap_or(format);
    let engine = Engine {
        robot,
        splitter: (options.columns == Columns::Split).then(|| Splitter::new(robot)),
        columns: options.columns,
        n,
    };
    let (reader, time, pending) = match format {
        Format::Csv => {
            let layout = CsvLayout::new(first, first_line, n).map_err(BatchError::Row)?;
            let time = layout.has_time();
            (Reader::Csv(layout), time, false)
        }
        Format::JsonLines => {
            let time = json_row(first, first_line, n).map_err(BatchError::Row)?.t.is_some();
            (Reader::Json(n), time, true)
        }
    };
    if out_format == Format::Csv {
        writeln!(output, "{}", header(n, options.columns, time))?;
    }
    let pool = (options.jobs > 1).then(|| rayon::ThreadPoolBuilder::new().num_threads(options.jobs).build());
    let pool = match pool {
        Some(Ok(p)) => Some(p),
        Some(Err(e)) => return Err(BatchError::Io(io::Error::other(e))),
        None => None,
    };
    // A reader thread fills the next chunk while this one is computed: at most three chunks
    // are in memory (one computed, one in the channel, one being read).
    let (sender, receiver) = std::sync::mpsc::sync_channel::<Result<Chunk, BatchError>>(1);
    std::thread::scope(|scope| {
        scope.spawn(move || {
            let mut line = line;
            while more {
                let mut next = Chunk::default();
                let filled = next.fill(&mut input, &mut line, CHUNK);
                more = matches!(filled, Ok(true));
                let message = filled.map(|_| next);
                if sender.send(message).is_err() {
                    return;
                }
            }
        });
        let mut rows = 0;
        if pending {
            rows += compute_chunk(&engine, &reader, time, out_format, &pool, options.jobs, &chunk, &mut output)?;
        }
        for next in receiver {
            let next = next?;
            rows += compute_chunk(&engine, &reader, time, out_format, &pool, options.jobs, &next, &mut output)?;
            progress(rows);
        }
        Ok(rows)
    })
}

/// Computes one chunk across the pool and writes its rows in order; how many rows it had.
#[allow(clippy::too_many_arguments)]
fn compute_chunk(
    engine: &Engine,
    reader: &Reader,
    time: bool,
    out_format: Format,
    pool: &Option<rayon::ThreadPool>,
    jobs: usize,
    chunk: &Chunk,
    output: &mut impl Write,
) -> Result<usize, BatchError> {
    let n = engine.n;
    // Each task's output up to its first bad row, and that row's error.
    let work = |lines: &[(usize, std::ops::Range<usize>)]| -> (Vec<u8>, Option<RowError>) {
        let mut ws = Workspace::new(n);
        let mut out = Vec::with_capacity(lines.len() * 20 * (n + 1));
        for (number, range) in lines {
            let row = match reader.row(&chunk.text[range.clone()], *number) {
                Ok(row) if row.t.is_some() == time => row,
                Ok(_) => {
                    let message = if time {
                        "this row has no `t`, the first one had"
                    } else {
                        "this row has a `t`, the first one had none"
                    };
                    return (out, Some(RowError::new(*number, 1, message)));
                }
                Err(e) => return (out, Some(e)),
            };
            let outcome = engine.compute(&row.state, &mut ws);
            match out_format {
                Format::Csv => engine.write_csv(row.t, &outcome, &mut out),
                Format::JsonLines => engine.write_json(row.t, &outcome, &mut out),
            }
        }
        (out, None)
    };
    let pieces: Vec<(Vec<u8>, Option<RowError>)> = match (pool, jobs) {
        (_, 1) => chunk.lines.chunks(TASK).map(work).collect(),
        (Some(pool), _) => pool.install(|| chunk.lines.par_chunks(TASK).map(work).collect()),
        (None, _) => chunk.lines.par_chunks(TASK).map(work).collect(),
    };
    for (piece, error) in pieces {
        output.write_all(&piece)?;
        if let Some(e) = error {
            return Err(BatchError::Row(e));
        }
    }
    Ok(chunk.lines.len())
}
