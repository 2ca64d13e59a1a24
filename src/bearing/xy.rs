//! (x, y) pairs for the right-hand sides.

/// An (x, y) pair. The right-hand sides are written on pairs so that both axes go through the
/// same vector instructions (each operation is element-wise, so the bits are those of the
/// scalar formulas).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Xy(pub [f64; 2]);

impl Xy {
    #[inline(always)]
    pub fn at(y: &[f64], i: usize) -> Xy {
        Xy([y[i], y[i + 1]])
    }

    /// self · k + add, each component by one fused multiply-add.
    #[inline(always)]
    pub fn mul_add(self, k: f64, add: Xy) -> Xy {
        Xy([
            self.0[0].mul_add(k, add.0[0]),
            self.0[1].mul_add(k, add.0[1]),
        ])
    }
}

impl std::ops::Add for Xy {
    type Output = Xy;
    #[inline(always)]
    fn add(self, o: Xy) -> Xy {
        Xy([self.0[0] + o.0[0], self.0[1] + o.0[1]])
    }
}

impl std::ops::Sub for Xy {
    type Output = Xy;
    #[inline(always)]
    fn sub(self, o: Xy) -> Xy {
        Xy([self.0[0] - o.0[0], self.0[1] - o.0[1]])
    }
}

impl std::ops::Mul<f64> for Xy {
    type Output = Xy;
    #[inline(always)]
    fn mul(self, k: f64) -> Xy {
        Xy([self.0[0] * k, self.0[1] * k])
    }
}

impl std::ops::Neg for Xy {
    type Output = Xy;
    #[inline(always)]
    fn neg(self) -> Xy {
        Xy([-self.0[0], -self.0[1]])
    }
}
