//! The program being recorded: its nodes, and the rules that simplify each operation as
//! it is recorded (constants folded, signs moved outward, opposite terms cancelled,
//! quarter turns exact, value numbering); then dead-code elimination (`live`).

use std::collections::HashMap;
use std::f64::consts::FRAC_PI_2;

/// A node's index in its program.
pub(super) type Id = u32;

/// A value the program reads: a joint variable or a robot parameter (0-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Input {
    Q(usize),
    Qd(usize),
    Qdd(usize),
    Parameter(usize),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Unary {
    Neg,
    Sin,
    Cos,
    Sqrt,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Binary {
    Add,
    Sub,
    Mul,
    Div,
}

/// One step of a straight-line program; operands precede the nodes that use them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Node {
    Const(f64),
    Input(Input),
    Unary(Unary, Id),
    Binary(Binary, Id, Id),
}

/// A node as a hash key: a constant by its bits.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub(super) enum Key {
    Const(u64),
    Input(Input),
    Unary(Unary, Id),
    Binary(Binary, Id, Id),
}

impl Node {
    pub(super) fn key(self) -> Key {
        match self {
            Node::Const(c) => Key::Const(c.to_bits()),
            Node::Input(i) => Key::Input(i),
            Node::Unary(op, a) => Key::Unary(op, a),
            Node::Binary(op, a, b) => Key::Binary(op, a, b),
        }
    }

    /// The nodes this one reads.
    pub(super) fn operands(self) -> impl Iterator<Item = Id> {
        let pair = match self {
            Node::Const(_) | Node::Input(_) => [None, None],
            Node::Unary(_, a) => [Some(a), None],
            Node::Binary(_, a, b) => [Some(a), Some(b)],
        };
        pair.into_iter().flatten()
    }

    /// The same node reading `map(operand)` instead of each operand.
    pub(super) fn renumbered(self, map: &[Id]) -> Node {
        let m = |a: Id| map[a as usize];
        match self {
            Node::Unary(op, a) => Node::Unary(op, m(a)),
            Node::Binary(op, a, b) => Node::Binary(op, m(a), m(b)),
            other => other,
        }
    }
}

impl Unary {
    pub(super) fn apply(self, x: f64) -> f64 {
        match self {
            Unary::Neg => -x,
            Unary::Sin => x.sin(),
            Unary::Cos => x.cos(),
            Unary::Sqrt => x.sqrt(),
        }
    }
}

impl Binary {
    pub(super) fn apply(self, x: f64, y: f64) -> f64 {
        match self {
            Binary::Add => x + y,
            Binary::Sub => x - y,
            Binary::Mul => x * y,
            Binary::Div => x / y,
        }
    }

    pub(super) fn symbol(self) -> char {
        match self {
            Binary::Add => '+',
            Binary::Sub => '-',
            Binary::Mul => '*',
            Binary::Div => '/',
        }
    }
}

impl Input {
    pub(super) fn value(self, q: &[f64], qd: &[f64], qdd: &[f64], parameters: &[f64]) -> f64 {
        match self {
            Input::Q(k) => q[k],
            Input::Qd(k) => qd[k],
            Input::Qdd(k) => qdd[k],
            Input::Parameter(k) => parameters[k],
        }
    }
}

pub(super) const ZERO: Id = 0;
pub(super) const ONE: Id = 1;

/// The program being recorded: its nodes, and each node's index by its key.
pub(super) struct Builder {
    pub(super) nodes: Vec<Node>,
    numbers: HashMap<Key, Id>,
}

impl Builder {
    /// An empty program holding the constants 0 (node [`ZERO`]) and 1 (node [`ONE`]).
    pub(super) fn new() -> Builder {
        let mut b = Builder { nodes: Vec::new(), numbers: HashMap::new() };
        b.constant(0.0);
        b.constant(1.0);
        b
    }

    /// The index of `node`, recorded if it is new.
    pub(super) fn intern(&mut self, node: Node) -> Id {
        let key = node.key();
        if let Some(&id) = self.numbers.get(&key) {
            return id;
        }
        let id = Id::try_from(self.nodes.len()).expect("a program has fewer than 2³² nodes");
        self.nodes.push(node);
        self.numbers.insert(key, id);
        id
    }

    /// The constant `c` (−0 is 0, so that every zero is node [`ZERO`]).
    pub(super) fn constant(&mut self, c: f64) -> Id {
        self.intern(Node::Const(c + 0.0))
    }

    pub(super) fn input(&mut self, i: Input) -> Id {
        self.intern(Node::Input(i))
    }

    fn number(&self, a: Id) -> Option<f64> {
        match self.nodes[a as usize] {
            Node::Const(c) => Some(c),
            _ => None,
        }
    }

    /// x when `a` is −x.
    fn negated(&self, a: Id) -> Option<Id> {
        match self.nodes[a as usize] {
            Node::Unary(Unary::Neg, x) => Some(x),
            _ => None,
        }
    }

    /// (c, x) when `a` is the product c·x of a constant and a non-constant.
    fn scaled(&self, a: Id) -> Option<(f64, Id)> {
        match self.nodes[a as usize] {
            Node::Binary(Binary::Mul, x, y) => match (self.number(x), self.number(y)) {
                (Some(c), None) => Some((c, y)),
                (None, Some(c)) => Some((c, x)),
                _ => None,
            },
            _ => None,
        }
    }

    /// a op b for a commutative op, operands in a fixed order.
    fn commutative(&mut self, op: Binary, a: Id, b: Id) -> Id {
        self.intern(Node::Binary(op, a.min(b), a.max(b)))
    }

    pub(super) fn add(&mut self, a: Id, b: Id) -> Id {
        match (self.number(a), self.number(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(0.0), None) => return b,
            (None, Some(0.0)) => return a,
            (Some(x), None) if x < 0.0 => return self.sub_constant(b, -x),
            (None, Some(y)) if y < 0.0 => return self.sub_constant(a, -y),
            _ => {}
        }
        if let Some(x) = self.minuend_of(b, a).or_else(|| self.minuend_of(a, b)) {
            return x;
        }
        match (self.negated(a), self.negated(b)) {
            (_, Some(y)) => self.sub(a, y),
            (Some(x), None) => self.sub(b, x),
            (None, None) => self.commutative(Binary::Add, a, b),
        }
    }

    /// x − c for a non-constant x.
    fn sub_constant(&mut self, x: Id, c: f64) -> Id {
        let k = self.constant(c);
        self.sub(x, k)
    }

    /// x + c for a non-constant x.
    fn add_constant(&mut self, x: Id, c: f64) -> Id {
        let k = self.constant(c);
        self.add(x, k)
    }

    /// x when `a` is x − `b`.
    fn minuend_of(&self, a: Id, b: Id) -> Option<Id> {
        match self.nodes[a as usize] {
            Node::Binary(Binary::Sub, x, y) if y == b => Some(x),
            _ => None,
        }
    }

    /// The other operand when `a` is `b` + y or y + `b`.
    fn other_term(&self, a: Id, b: Id) -> Option<Id> {
        match self.nodes[a as usize] {
            Node::Binary(Binary::Add, x, y) if x == b => Some(y),
            Node::Binary(Binary::Add, x, y) if y == b => Some(x),
            _ => None,
        }
    }

    /// a − b when one side cancels part of the other: (b + y) − b = y, a − (a − y) = y,
    /// a − (a + y) = −y, (b − y) − b = −y.
    fn cancelled_difference(&mut self, a: Id, b: Id) -> Option<Id> {
        if let Some(y) = self.other_term(a, b) {
            return Some(y);
        }
        match (self.nodes[a as usize], self.nodes[b as usize]) {
            (_, Node::Binary(Binary::Sub, x, y)) if x == a => Some(y),
            (Node::Binary(Binary::Sub, x, y), _) if x == b => Some(self.neg(y)),
            _ => self.other_term(b, a).map(|y| self.neg(y)),
        }
    }

    pub(super) fn sub(&mut self, a: Id, b: Id) -> Id {
        if a == b {
            return ZERO;
        }
        match (self.number(a), self.number(b)) {
            (Some(x), Some(y)) => return self.constant(x - y),
            (Some(0.0), None) => return self.neg(b),
            (None, Some(0.0)) => return a,
            (Some(x), None) if x < 0.0 => {
                let sum = self.add_constant(b, -x);
                return self.neg(sum);
            }
            (None, Some(y)) if y < 0.0 => return self.add_constant(a, -y),
            _ => {}
        }
        if let Some(d) = self.cancelled_difference(a, b) {
            return d;
        }
        match (self.negated(a), self.negated(b)) {
            (_, Some(y)) => self.add(a, y),
            (Some(x), None) => {
                let sum = self.add(x, b);
                self.neg(sum)
            }
            (None, None) => self.intern(Node::Binary(Binary::Sub, a, b)),
        }
    }

    pub(super) fn mul(&mut self, a: Id, b: Id) -> Id {
        match (self.number(a), self.number(b)) {
            (Some(x), Some(y)) => self.constant(x * y),
            (Some(c), None) => self.scale(c, b),
            (None, Some(c)) => self.scale(c, a),
            (None, None) => match (self.negated(a), self.negated(b)) {
                (Some(x), Some(y)) => self.mul(x, y),
                (Some(x), None) => {
                    let product = self.mul(x, b);
                    self.neg(product)
                }
                (None, Some(y)) => {
                    let product = self.mul(a, y);
                    self.neg(product)
                }
                (None, None) => self.commutative(Binary::Mul, a, b),
            },
        }
    }

    /// c·x for a constant c and a non-constant x; a negative c is a negation of |c|·x, so
    /// that the sign can be absorbed later.
    fn scale(&mut self, c: f64, x: Id) -> Id {
        if c == 0.0 {
            return ZERO;
        }
        if c == 1.0 {
            return x;
        }
        if c < 0.0 {
            let product = self.scale(-c, x);
            return self.neg(product);
        }
        if let Some(y) = self.negated(x) {
            let product = self.scale(c, y);
            return self.neg(product);
        }
        if let Some((d, y)) = self.scaled(x) {
            return self.scale(c * d, y);
        }
        let k = self.constant(c);
        self.commutative(Binary::Mul, k, x)
    }

    pub(super) fn div(&mut self, a: Id, b: Id) -> Id {
        match (self.number(a), self.number(b)) {
            (Some(x), Some(y)) => self.constant(x / y),
            (Some(0.0), None) => ZERO,
            (None, Some(1.0)) => a,
            _ => self.intern(Node::Binary(Binary::Div, a, b)),
        }
    }

    pub(super) fn neg(&mut self, a: Id) -> Id {
        if let Some(c) = self.number(a) {
            return self.constant(-c);
        }
        if let Some(x) = self.negated(a) {
            return x;
        }
        match self.nodes[a as usize] {
            Node::Binary(Binary::Sub, x, y) => self.sub(y, x),
            _ => self.intern(Node::Unary(Unary::Neg, a)),
        }
    }

    pub(super) fn sqrt(&mut self, a: Id) -> Id {
        match self.number(a) {
            Some(c) => self.constant(c.sqrt()),
            None => self.intern(Node::Unary(Unary::Sqrt, a)),
        }
    }

    /// (sin a, cos a): exact for a multiple of π/2, rotated for x + k·π/2.
    pub(super) fn sin_cos(&mut self, a: Id) -> (Id, Id) {
        if let Some(c) = self.number(a) {
            let (s, c) = match quarter_turns(c) {
                Some(k) => [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)][k.rem_euclid(4) as usize],
                None => c.sin_cos(),
            };
            return (self.constant(s), self.constant(c));
        }
        if let Some((x, k)) = self.quarter_turn_offset(a) {
            let (s, c) = self.sin_cos(x);
            let (ns, nc) = (self.neg(s), self.neg(c));
            return [(s, c), (c, ns), (ns, nc), (nc, s)][k.rem_euclid(4) as usize];
        }
        (self.intern(Node::Unary(Unary::Sin, a)), self.intern(Node::Unary(Unary::Cos, a)))
    }

    /// (x, k) when `a` is x + k·π/2 or x − k·π/2 (then −k).
    fn quarter_turn_offset(&self, a: Id) -> Option<(Id, i64)> {
        let turns = |c: Id| self.number(c).and_then(quarter_turns);
        match self.nodes[a as usize] {
            Node::Binary(Binary::Add, x, y) => turns(x).map(|k| (y, k)).or_else(|| turns(y).map(|k| (x, k))),
            Node::Binary(Binary::Sub, x, y) => turns(y).map(|k| (x, -k)),
            _ => None,
        }
    }
}

/// k when `c` is the double nearest k·π/2 (|k| ≤ 64): how `pi/2`, `-pi/2`, `3*pi/2` of a
/// robot file evaluate. Only exact equality counts; nothing is snapped.
#[expect(
    clippy::cast_possible_truncation,
    clippy::float_cmp,
    reason = "k is rounded and |k| ≤ 64 is checked; only an exact match of the double counts"
)]
fn quarter_turns(c: f64) -> Option<i64> {
    let k = (c / FRAC_PI_2).round();
    (k.abs() <= 64.0 && k * FRAC_PI_2 == c).then_some(k as i64)
}

/// The nodes the outputs reach, renumbered in their order, and the outputs' new indices.
pub(super) fn live(nodes: &[Node], outputs: &[Id]) -> (Vec<Node>, Vec<Id>) {
    let mut reached = vec![false; nodes.len()];
    outputs.iter().for_each(|&o| reached[o as usize] = true);
    for (k, node) in nodes.iter().enumerate().rev() {
        if reached[k] {
            node.operands().for_each(|a| reached[a as usize] = true);
        }
    }
    let mut map = vec![Id::MAX; nodes.len()];
    let mut kept = Vec::new();
    for (k, node) in nodes.iter().enumerate().filter(|(k, _)| reached[*k]) {
        map[k] = Id::try_from(kept.len()).expect("fewer nodes than recorded");
        kept.push(node.renumbered(&map));
    }
    (kept, outputs.iter().map(|&o| map[o as usize]).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs `f` on a fresh builder with inputs x = q₀, y = q̇₀.
    fn on_fresh(f: impl FnOnce(&mut Builder, Id, Id)) {
        let mut b = Builder::new();
        let (x, y) = (b.input(Input::Q(0)), b.input(Input::Qd(0)));
        f(&mut b, x, y);
    }

    #[test]
    fn identities_fold_away() {
        on_fresh(|b, x, _| {
            let (two, three) = (b.constant(2.0), b.constant(3.0));
            assert_eq!(b.add(x, ZERO), x);
            assert_eq!(b.sub(x, ZERO), x);
            assert_eq!(b.mul(ONE, x), x);
            assert_eq!(b.mul(x, ZERO), ZERO);
            assert_eq!(b.sub(x, x), ZERO);
            let minus_x = b.neg(x);
            assert_eq!(b.neg(minus_x), x);
            assert_eq!(b.sub(ZERO, x), minus_x);
            let six = b.mul(two, three);
            assert_eq!(b.number(six), Some(6.0));
            let two_x = b.mul(two, x);
            let six_x = b.mul(three, two_x);
            assert_eq!(b.scaled(six_x), Some((6.0, x)));
        });
    }

    #[test]
    fn negations_are_absorbed() {
        on_fresh(|b, x, y| {
            let minus_y = b.neg(y);
            assert_eq!(b.add(x, minus_y), b.sub(x, y));
            assert_eq!(b.sub(x, minus_y), b.add(x, y));
            let minus_x = b.neg(x);
            assert_eq!(b.mul(minus_x, minus_y), b.mul(x, y));
            let two = b.constant(2.0);
            let two_x = b.mul(two, x);
            let minus_two = b.constant(-2.0);
            let minus_two_x = b.mul(minus_two, x);
            assert_eq!(b.negated(minus_two_x), Some(two_x));
            assert_eq!(b.add(y, minus_two_x), b.sub(y, two_x));
            let minus_one = b.constant(-1.0);
            assert_eq!(b.add(y, minus_one), b.sub_constant(y, 1.0));
        });
    }

    #[test]
    fn opposite_terms_cancel() {
        on_fresh(|b, x, y| {
            let (sum, difference) = (b.add(x, y), b.sub(y, x));
            assert_eq!(b.add(x, difference), y);
            assert_eq!(b.sub(sum, x), y);
            assert_eq!(b.sub(y, difference), x);
            assert_eq!(b.sub(x, sum), b.neg(y));
            assert_eq!(b.sub(difference, y), b.neg(x));
        });
    }

    #[test]
    fn repeated_operations_are_recorded_once() {
        on_fresh(|b, x, y| {
            let before = b.nodes.len();
            let (xy, yx) = (b.mul(x, y), b.mul(y, x));
            let (s, t) = (b.add(xy, x), b.add(x, yx));
            assert_eq!((xy, s), (yx, t));
            assert_eq!(b.nodes.len(), before + 2);
        });
    }

    #[test]
    fn quarter_turns_are_exact() {
        on_fresh(|b, x, _| {
            let minus_half_pi = b.constant(-FRAC_PI_2);
            let (s, c) = b.sin_cos(minus_half_pi);
            assert_eq!((b.number(s), b.number(c)), (Some(-1.0), Some(0.0)));
            let half_pi = b.constant(FRAC_PI_2);
            let shifted = b.add(x, half_pi);
            let (sin_x, cos_x) = b.sin_cos(x);
            assert_eq!(b.sin_cos(shifted), (cos_x, b.neg(sin_x)));
        });
    }

    #[test]
    fn dead_operations_are_dropped() {
        let nodes =
            [Node::Const(0.0), Node::Input(Input::Q(0)), Node::Unary(Unary::Sin, 1), Node::Unary(Unary::Cos, 1)];
        let (kept, outputs) = live(&nodes, &[3]);
        assert_eq!(kept, [Node::Input(Input::Q(0)), Node::Unary(Unary::Cos, 0)]);
        assert_eq!(outputs, [1]);
    }
}
