//! The recursion over many joint states: rows in (CSV or JSON lines, see [`rows`]), one
//! output row per input row, in order.
//!
//! Every row runs the same [`inverse_dynamics`] as `nelab trace`, so τ is bitwise the same.
//! Rows are read in blocks of [`BLOCK`] bytes and each block is shared across cores (rayon),
//! so memory stays constant for any length and the output keeps the input's order.
//!
//! The parts of τ = M(q) q̈ + V(q, q̇) + G(q) (the notes' terms) come from the same recursion:
//! M q̈ with q̇ = 0, no gravity and no tip load; V with q̈ = 0, no gravity, no tip load;
//! G with q̇ = q̈ = 0 and no tip load. With a tip load, τ − (M q̈ + V + G) is the load's share.

pub mod rows;

use crate::dynamics::{JointState, Tip, Value};
use crate::dynamics::{Quantity, Robot, Trace, Workspace, inverse_dynamics, trace};
use nalgebra::Vector3;
use rayon::prelude::*;
use rows::{CsvLayout, Format, RowError, json_row};
use std::io::{self, BufRead, Write};
use std::sync::mpsc;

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
pub struct BatchOptions {
    /// What each output row holds: τ alone, or τ split into M q̈, V and G.
    pub columns: Columns,
    /// The input's format; `None` detects it from the first line.
    pub input: Option<Format>,
    /// The output's format; `None` writes the input's.
    pub output: Option<Format>,
    /// Threads: 0 for every core, 1 for none but the caller's; at most [`max_jobs`].
    pub jobs: usize,
}

impl Default for BatchOptions {
    fn default() -> Self {
        BatchOptions { columns: Columns::Tau, input: None, output: None, jobs: 0 }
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
    /// M(q) q̈, one entry per joint.
    pub m_qdd: Vec<f64>,
    /// V(q, q̇): the Coriolis and centrifugal terms.
    pub v: Vec<f64>,
    /// G(q): the gravity terms.
    pub g: Vec<f64>,
}

/// The two arms the parts are computed on: without gravity and tip load, and without tip load.
#[derive(Clone, Debug)]
pub struct Splitter {
    inertial: Robot<f64>,
    gravitational: Robot<f64>,
}

impl Splitter {
    /// A splitter for `robot` (its gravity-free copy made once).
    pub fn new(robot: &Robot<f64>) -> Splitter {
        let mut gravitational = robot.clone();
        gravitational.tip = Tip::default();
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
    /// The time t, in seconds.
    pub t: f64,
    /// τ(t), one entry per joint.
    pub tau: Vec<f64>,
    /// τ(t) split into M q̈, V and G.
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
            match &trace.get(quantity, link)?.value {
                Value::Vector(v) => Some(v.iter().copied().collect()),
                Value::Scalar(x) => Some(vec![*x]),
            }
        }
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

/// The CSV header of the output; `--all`'s columns in the notes' names (`spelling::column`).
pub fn header(n: usize, columns: Columns, time: bool, convention: crate::dynamics::Convention) -> String {
    let mut names: Vec<String> = time.then(|| "t".to_string()).into_iter().collect();
    let joints = |prefix: &'static str| (1..=n).map(move |i| format!("{prefix}{i}"));
    names.extend(joints("tau"));
    match columns {
        Columns::Tau => {}
        Columns::Split => names.extend(joints("Mqdd").chain(joints("V")).chain(joints("G"))),
        Columns::All => {
            for i in 1..=n {
                for key in LINK_FIELDS {
                    names
                        .extend((0..components(key)).map(|k| crate::dynamics::spelling::column(key, i, k, convention)));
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

/// The error of a row whose τ (or a part of it) overflowed: finite input, no finite answer.
fn not_finite(o: &Outcome, line: usize) -> Option<RowError> {
    use crate::i18n::Message;
    use crate::i18n::limits::{LimitsMsg, lang};
    let finite = |k: usize| {
        o.tau[k].is_finite()
            && o.parts.as_ref().is_none_or(|p| p.m_qdd[k].is_finite() && p.v[k].is_finite() && p.g[k].is_finite())
    };
    let joint = (0..o.tau.len()).find(|&k| !finite(k))? + 1;
    let lang = lang();
    Some(
        RowError::new(line, 1, LimitsMsg::TauNotFinite { joint }.text(lang))
            .hint(LimitsMsg::TauNotFiniteHint.text(lang)),
    )
}

/// The most threads a batch runs: four per core (more only cost their start and their stacks).
pub fn max_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get) * 4
}

/// x as the shortest decimal that reads back as the same double (`1e-7`, `0.5`), as
/// serde_json writes it (both by zmij); `NaN`, `inf`, `-inf` as `{x:?}`.
fn number(out: &mut Vec<u8>, x: f64) {
    out.extend_from_slice(zmij::Buffer::new().format(x).as_bytes());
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
        entry.insert("joint".into(), json!(link.joint().to_string()));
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
    /// JSON lines of an n-joint arm, and whether the first row had a `t`.
    Json(usize, bool),
}

/// What one line of the input holds.
enum Line {
    Blank,
    /// A row: its time; its state went into the caller's buffer.
    Row(Option<f64>),
}

impl Reader {
    /// The line at the start of `text` (line `number`), its state put in `state`, and the
    /// bytes it took with its `\n`.
    fn line(&self, text: &[u8], number: usize, state: &mut JointState<f64>) -> (Result<Line, RowError>, usize) {
        if let Reader::Csv(layout) = self
            && let Some((t, used)) = layout.read_plain(text, state)
        {
            return (Ok(Line::Row(t)), used);
        }
        let used = text.iter().position(|&b| b == b'\n').map_or(text.len(), |k| k + 1);
        (self.careful(&text[..used], number, state), used)
    }

    /// A line the plain path left: blank, unusual but valid, or an error.
    fn careful(&self, bytes: &[u8], number: usize, state: &mut JointState<f64>) -> Result<Line, RowError> {
        let text = text_of(bytes, number)?;
        if text.trim().is_empty() {
            return Ok(Line::Blank);
        }
        let row = match self {
            Reader::Csv(layout) => layout.row(text, number)?,
            Reader::Json(n, time) => {
                let row = json_row(text, number, *n)?;
                if row.t.is_some() != *time {
                    let message = if *time {
                        "this row has no `t`, the first one had"
                    } else {
                        "this row has a `t`, the first one had none"
                    };
                    return Err(RowError::new(number, 1, message));
                }
                row
            }
        };
        state.clone_from(&row.state);
        Ok(Line::Row(row.t))
    }
}

/// A line's bytes as text without its `\n` or `\r`.
fn text_of(bytes: &[u8], number: usize) -> Result<&str, RowError> {
    let text = std::str::from_utf8(bytes).map_err(|e| RowError::new(number, e.valid_up_to() + 1, "not UTF-8 text"))?;
    Ok(text.trim_end_matches(['\n', '\r']))
}

/// Bytes read at a time: a block ends after the last whole line in it, so no line may be
/// longer. At most five blocks and their output are in memory at once.
pub const BLOCK: usize = 1 << 21;
/// Bytes one task computes (some forty rows of a six-joint arm), cut after a `\n`.
const PIECE: usize = 1 << 14;

/// Why reading stopped early.
enum Stop {
    Io(io::Error),
    /// A line longer than [`BLOCK`].
    LongLine,
}

impl Stop {
    /// The error, for a stop at line `line`.
    fn at(self, line: usize) -> BatchError {
        match self {
            Stop::Io(e) => BatchError::Io(e),
            Stop::LongLine => BatchError::Row(
                RowError::new(line, 1, format!("a line longer than {} MiB", BLOCK >> 20))
                    .hint("each line is one joint state, a few hundred characters"),
            ),
        }
    }
}

/// The input in blocks of whole lines.
struct Blocks<R> {
    input: R,
    /// The start of a line the last block left.
    carry: Vec<u8>,
}

impl<R: BufRead> Blocks<R> {
    /// The next block of whole lines in `buf` (at the end of the input the last may have no
    /// `\n`); empty at the end.
    fn next(&mut self, mut buf: Vec<u8>) -> Result<Vec<u8>, Stop> {
        buf.clear();
        buf.append(&mut self.carry);
        loop {
            let data = match self.input.fill_buf() {
                Ok(data) => data,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(Stop::Io(e)),
            };
            if data.is_empty() {
                return Ok(buf);
            }
            let take = data.len().min(BLOCK.saturating_sub(buf.len()));
            buf.extend_from_slice(&data[..take]);
            self.input.consume(take);
            if buf.len() >= BLOCK {
                // The carry is the start of a line: no `\n` means a line longer than BLOCK.
                let end = buf.iter().rposition(|&b| b == b'\n').ok_or(Stop::LongLine)? + 1;
                self.carry.extend_from_slice(&buf[end..]);
                buf.truncate(end);
                return Ok(buf);
            }
        }
    }
}

/// The first line of `block` with something on it: its start and the next line's, with
/// `lines` counting the lines up to it.
fn first_line(block: &[u8], lines: &mut usize) -> Result<Option<(usize, usize)>, RowError> {
    let mut start = 0;
    for bytes in block.split_inclusive(|&b| b == b'\n') {
        *lines += 1;
        if !text_of(bytes, *lines)?.trim().is_empty() {
            return Ok(Some((start, start + bytes.len())));
        }
        start += bytes.len();
    }
    Ok(None)
}

/// `text` cut after a `\n` every [`PIECE`] bytes or so.
fn pieces(text: &[u8]) -> Vec<&[u8]> {
    let mut pieces = Vec::with_capacity(text.len() / PIECE + 1);
    let mut rest = text;
    while rest.len() > PIECE {
        let cut = rest[PIECE..].iter().position(|&b| b == b'\n').map_or(rest.len(), |k| PIECE + k + 1);
        let (piece, tail) = rest.split_at(cut);
        pieces.push(piece);
        rest = tail;
    }
    if !rest.is_empty() {
        pieces.push(rest);
    }
    pieces
}

/// One task's share of a block: its output, how many lines and rows it read, and the error
/// that stopped it (its line counted from the piece's first).
struct Piece {
    out: Vec<u8>,
    lines: usize,
    rows: usize,
    error: Option<RowError>,
}

/// The rows of one batch, read and computed.
struct Work<'e> {
    engine: Engine<'e>,
    reader: Reader,
    format: Format,
    pool: Option<rayon::ThreadPool>,
    jobs: usize,
}

impl Work<'_> {
    /// The lines of `text`, each computed and written to `out` (emptied first).
    fn piece(&self, text: &[u8], mut out: Vec<u8>) -> Piece {
        let engine = &self.engine;
        let mut ws = Workspace::new(engine.n);
        let mut state = JointState::zeros(engine.n);
        out.clear();
        out.reserve(text.len());
        let mut piece = Piece { out, lines: 0, rows: 0, error: None };
        let mut at = 0;
        while at < text.len() {
            piece.lines += 1;
            let (line, used) = self.reader.line(&text[at..], piece.lines, &mut state);
            at += used;
            match line {
                Ok(Line::Blank) => {}
                Ok(Line::Row(t)) => {
                    let outcome = engine.compute(&state, &mut ws);
                    if let Some(e) = not_finite(&outcome, piece.lines) {
                        piece.error = Some(e);
                        break;
                    }
                    match self.format {
                        Format::Csv => engine.write_csv(t, &outcome, &mut piece.out),
                        Format::JsonLines => engine.write_json(t, &outcome, &mut piece.out),
                    }
                    piece.rows += 1;
                }
                Err(e) => {
                    piece.error = Some(e);
                    break;
                }
            }
        }
        piece
    }

    /// A block's pieces, computed across the pool, in order, written in buffers from `spare`
    /// (reused: freeing and faulting them in again for every block would cost more than the
    /// arithmetic).
    fn block(&self, text: &[u8], spare: &mut Vec<Vec<u8>>) -> Vec<Piece> {
        let pieces: Vec<(&[u8], Vec<u8>)> =
            pieces(text).into_iter().map(|text| (text, spare.pop().unwrap_or_default())).collect();
        let work = |(text, out): (&[u8], Vec<u8>)| self.piece(text, out);
        match (&self.pool, self.jobs) {
            (_, 1) => pieces.into_iter().map(work).collect(),
            (Some(pool), _) => pool.install(|| pieces.into_par_iter().map(work).collect()),
            (None, _) => pieces.into_par_iter().map(work).collect(),
        }
    }
}

/// Runs the recursion on every row of `input` and writes one line per row to `output`;
/// `progress` hears the number of rows done after each block. Returns the number of rows.
///
/// The output starts with a CSV header (`t` if the input has it, then `tau1…`, then the
/// parts or fields asked for); JSON lines carry the same names (`t`, `tau`, `Mqdd`, `V`,
/// `G`, `links`). A bad row stops the batch; what was written before it stays written.
///
/// Three threads pass blocks of [`BLOCK`] bytes along: one reads, one computes (sharing
/// each block across the pool, `jobs` threads), this one writes, in order.
///
/// # Errors
/// A malformed header or row (line and column), a line longer than [`BLOCK`], or an I/O error.
///
/// # Examples
/// ```
/// use nelab::batch::{BatchOptions, batch};
/// let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
/// let input = "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0.5,0.1,0,0,0,0\n0.1,0.6,0.2,1,1,0,0\n";
/// let mut out = Vec::new();
/// let rows = batch(&robot, input.as_bytes(), &mut out, &BatchOptions::default(), &mut |_| {}).unwrap();
/// assert_eq!(rows, 2);
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.starts_with("t,tau1,tau2\n0.0,"));
/// ```
pub fn batch(
    robot: &Robot<f64>,
    input: impl BufRead + Send,
    mut output: impl Write,
    options: &BatchOptions,
    progress: &mut dyn FnMut(usize),
) -> Result<usize, BatchError> {
    let n = robot.dof();
    let mut blocks = Blocks { input, carry: Vec::new() };
    // The first line with something on it: the header, or the first JSON row.
    let mut block = Vec::new();
    let mut lines = 0;
    let (number, start, next) = loop {
        block = blocks.next(block).map_err(|stop| stop.at(lines + 1))?;
        if block.is_empty() {
            return Ok(0);
        }
        if let Some((start, next)) = first_line(&block, &mut lines).map_err(BatchError::Row)? {
            break (lines, start, next);
        }
    };
    let first = text_of(&block[start..next], number).map_err(BatchError::Row)?;
    let format = options.input.unwrap_or_else(|| Format::detect(first));
    let (reader, time) = match format {
        Format::Csv => {
            let layout = CsvLayout::new(first, number, n).map_err(BatchError::Row)?;
            let time = layout.has_time();
            (Reader::Csv(layout), time)
        }
        Format::JsonLines => {
            let time = json_row(first, number, n).map_err(BatchError::Row)?.t.is_some();
            (Reader::Json(n, time), time)
        }
    };
    // The header is read; a JSON first line is a row.
    let (data, mut lines) = match format {
        Format::Csv => (next, number),
        Format::JsonLines => (start, number - 1),
    };
    block.drain(..data);
    let format = options.output.unwrap_or(format);
    if format == Format::Csv {
        writeln!(output, "{}", header(n, options.columns, time, robot.convention))?;
    }
    let jobs = options.jobs.min(max_jobs());
    let pool = match (jobs > 1).then(|| rayon::ThreadPoolBuilder::new().num_threads(jobs).build()) {
        Some(Ok(p)) => Some(p),
        Some(Err(e)) => return Err(BatchError::Io(io::Error::other(e))),
        None => None,
    };
    let engine = Engine {
        robot,
        splitter: (options.columns == Columns::Split).then(|| Splitter::new(robot)),
        columns: options.columns,
        n,
    };
    let work = Work { engine, reader, format, pool, jobs };
    let work = &work;
    let (block_sender, block_receiver) = mpsc::sync_channel::<Result<Vec<u8>, Stop>>(1);
    let (done_sender, done_receiver) = mpsc::sync_channel::<Result<Vec<Piece>, Stop>>(1);
    // Blocks go back to the reader once computed.
    let (free_sender, free_receiver) = mpsc::sync_channel::<Vec<u8>>(2);
    // And the pieces' outputs go back to the computing thread once written.
    let (spare_sender, spare_receiver) = mpsc::sync_channel::<Vec<Vec<u8>>>(2);
    std::thread::scope(|scope| {
        scope.spawn(move || {
            let mut next = Ok(block);
            loop {
                let last = next.is_err();
                if block_sender.send(next).is_err() || last {
                    return;
                }
                next = blocks.next(free_receiver.try_recv().unwrap_or_default());
                if next.as_ref().is_ok_and(Vec::is_empty) {
                    return;
                }
            }
        });
        scope.spawn(move || {
            for message in block_receiver {
                let done = message.map(|text| {
                    let mut spare: Vec<Vec<u8>> = spare_receiver.try_iter().flatten().collect();
                    let pieces = work.block(&text, &mut spare);
                    let _ = free_sender.try_send(text);
                    pieces
                });
                if done_sender.send(done).is_err() {
                    return;
                }
            }
        });
        let mut rows = 0;
        for done in done_receiver {
            let mut written = Vec::new();
            for piece in done.map_err(|stop| stop.at(lines + 1))? {
                output.write_all(&piece.out)?;
                written.push(piece.out);
                rows += piece.rows;
                if let Some(mut e) = piece.error {
                    e.line += lines;
                    return Err(BatchError::Row(e));
                }
                lines += piece.lines;
            }
            let _ = spare_sender.try_send(written);
            progress(rows);
        }
        Ok(rows)
    })
}
