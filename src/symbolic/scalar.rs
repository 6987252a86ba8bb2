//! `Expr` as a scalar of the dynamics core: `Robot<Expr>` runs the recursion unchanged.

use super::{Expr, trig};
use crate::dynamics::Scalar;
use num_traits::{One, Zero};

impl Zero for Expr {
    fn zero() -> Expr {
        Expr::zero()
    }
    fn is_zero(&self) -> bool {
        Expr::is_zero(self)
    }
}

impl One for Expr {
    fn one() -> Expr {
        Expr::one()
    }
}

impl Scalar for Expr {
    fn sin_cos(&self) -> (Expr, Expr) {
        trig::sin_cos(self)
    }

    fn from_ratio(num: i32, den: i32) -> Expr {
        Expr::ratio(i64::from(num), i64::from(den))
    }
}
