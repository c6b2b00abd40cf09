//! Settling: how the paper comes to rest between operations, and replaying
//! a log. The state is a deterministic function of the log: each recorded
//! operation is applied to the settled state of the one before and the
//! paper is settled again, always by the same calls into the solver
//! ([`SettleDef`]), whether a replay makes them in one go or the app's
//! worker makes them a few per frame. Nothing here looks at a clock.

use crate::operation::Operation;
use crate::recording;
use crate::sheet::Sheet;

/// How the paper settles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettleDef {
    /// Solver iterations per call (one call is the unit the app's worker
    /// slices time by).
    pub iterations_per_call: u32,
    /// Settled when every spring is within this relative length error.
    pub tolerance: f64,
    /// Calls after the last change before giving up: a paper that will not
    /// converge is kept as it is then (stuck).
    pub max_calls: u32,
    /// The largest relative spring error an operation may leave and still be
    /// committed: above it the paper is stretched and the operation is
    /// refused. Far above `tolerance`, because a recorded state is exact only
    /// to its grid (2⁻²⁰ of the sheet): a folded crane's short edges keep
    /// errors of 10⁻⁵ that no settling removes, and a fold the springs carry
    /// relaxes each increment to 10⁻⁴ before settling; far below what paper
    /// that cannot be shows (0.2 and more, seen by the fuzzer).
    pub accepted: f64,
}

pub const SETTLE: SettleDef = SettleDef {
    iterations_per_call: 25,
    tolerance: 1e-5,
    max_calls: 400,
    accepted: 1e-3,
};

impl Default for SettleDef {
    fn default() -> Self {
        SETTLE
    }
}

/// A replay that would make more faces than this stops with an error
/// (`MAX_SEGMENTS` + 1: every segment of a log splits at most one face).
pub const MAX_FACES: usize = crate::operation::MAX_SEGMENTS + 1;

/// How far settling has got since the last change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettleReport {
    /// Solver iterations since the last change.
    pub iterations: u32,
    /// The largest relative spring error now.
    pub max_error: f64,
    /// Converged to the tolerance.
    pub settled: bool,
    /// Out of calls without converging (the paper is at rest all the same).
    pub stuck: bool,
}

impl SettleReport {
    pub fn at_rest(&self) -> bool {
        self.settled || self.stuck
    }
}

/// Settling counted from the last change of a sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct Settling {
    def: SettleDef,
    calls: u32,
    report: SettleReport,
}

impl Settling {
    /// Settling that starts now (after a change), from the error `max_error`.
    pub fn start(def: SettleDef, max_error: f64) -> Self {
        Settling {
            def,
            calls: 0,
            report: SettleReport { iterations: 0, max_error, settled: false, stuck: false },
        }
    }

    /// Nothing left to settle.
    pub fn at_rest(max_error: f64) -> Self {
        Settling {
            def: SETTLE,
            calls: 0,
            report: SettleReport { iterations: 0, max_error, settled: true, stuck: false },
        }
    }

    pub fn report(&self) -> SettleReport {
        self.report
    }

    /// One call into the solver, unless the sheet is at rest already.
    pub fn step(&mut self, sheet: &mut Sheet) -> SettleReport {
        if self.report.at_rest() {
            return self.report;
        }
        let r = sheet.relax(self.def.iterations_per_call, self.def.tolerance);
        self.calls += 1;
        self.report.iterations += r.iterations;
        self.report.max_error = r.max_error;
        self.report.settled = r.settled;
        self.report.stuck = !r.settled && self.calls >= self.def.max_calls;
        self.report
    }

    /// Calls until at rest.
    pub fn finish(&mut self, sheet: &mut Sheet) -> SettleReport {
        while !self.step(sheet).at_rest() {}
        self.report
    }
}

/// Settles a sheet in one go; whether it converged.
pub fn settle_fully(sheet: &mut Sheet, def: &SettleDef) -> bool {
    (0..def.max_calls).any(|_| sheet.relax(def.iterations_per_call, def.tolerance).settled)
}

/// A step of a log that cannot be made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReplayError {
    /// The index of the operation.
    pub step: usize,
    /// For the user: "Step n cannot be made: …".
    pub message: String,
    /// A short stable code: 'not-there', 'crease-pattern', 'too-many-faces', …
    pub reason: &'static str,
}

impl std::fmt::Display for ReplayError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ReplayError {}

/// Applies one recorded operation to a settled sheet and settles it
/// (`step` is its index, for the message). On an error the sheet may be
/// changed: callers restore a snapshot.
pub fn replay_step(sheet: &mut Sheet, op: &Operation, step: usize, max_faces: usize) -> Result<(), ReplayError> {
    recording::apply(sheet, op).map_err(|e| ReplayError {
        step,
        message: format!("Step {} cannot be made: {e}", step + 1),
        reason: e.reason(),
    })?;
    if sheet.paper.faces.len() > max_faces {
        return Err(ReplayError {
            step,
            message: format!("Step {} makes more than {max_faces} faces", step + 1),
            reason: "too-many-faces",
        });
    }
    settle_fully(sheet, &SETTLE);
    Ok(())
}

/// A log replayed one step at a time from a fresh sheet, the state after
/// each step kept as snapshot bytes (for the history of a sequence).
pub struct Replay {
    sheet: Sheet,
    ops: Vec<Operation>,
    next: usize,
    max_faces: usize,
}

impl Replay {
    pub fn new(ops: Vec<Operation>, max_faces: usize) -> Self {
        let mut sheet = Sheet::default();
        sheet.refuse_blocked = false;
        settle_fully(&mut sheet, &SETTLE);
        Replay { sheet, ops, next: 0, max_faces }
    }

    pub fn sheet(&self) -> &Sheet {
        &self.sheet
    }

    /// The sheet replayed, to fold on live: folds no layer order allows are refused again.
    pub fn into_sheet(self) -> Sheet {
        let mut sheet = self.sheet;
        sheet.refuse_blocked = true;
        sheet
    }

    pub fn len(&self) -> usize {
        self.ops.len()
    }

    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    /// Steps made so far.
    pub fn done(&self) -> usize {
        self.next
    }

    /// Makes the next step; Ok(false) when there is none left.
    pub fn step(&mut self) -> Result<bool, ReplayError> {
        let Some(op) = self.ops.get(self.next) else { return Ok(false) };
        replay_step(&mut self.sheet, op, self.next, self.max_faces)?;
        self.next += 1;
        Ok(true)
    }
}

/// A whole log replayed onto a fresh sheet.
pub fn replay(ops: Vec<Operation>, max_faces: usize) -> Result<Sheet, ReplayError> {
    let mut replay = Replay::new(ops, max_faces);
    while replay.step()? {}
    Ok(replay.into_sheet())
}
