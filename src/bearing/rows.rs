//! The rows of rolling elements (docs/model.md §3b): a double-row bearing is two rows of Z balls
//! between the same two races (Petersen et al. 2015), the kinematics of each row identical. The
//! model numbers its rows·Z balls ball by ball: ball k of row r (both 0-based) is element
//! k·rows + r, so that the per-ball outputs are a Z × rows array (FMI 3's dimensions
//! `bearing.n_balls`, `bearing.rows`, row-major) and one row is numbered as before.

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use std::iter::StepBy;
use std::ops::Range;

/// How many rows of how many balls, and where the second row's balls sit in the cage.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RowLayout {
    /// Z, the balls of each row.
    pub balls_per_row: usize,
    /// The number of rows (1 or 2).
    pub rows: usize,
    /// The second row's balls' angular offset from the first row's (rad): 0 side by side,
    /// π/Z half a ball pitch.
    pub stagger_rad: f64,
}

impl RowLayout {
    /// One row of `balls` balls: today's single-row bearing.
    pub fn single(balls: usize) -> RowLayout {
        RowLayout {
            balls_per_row: balls,
            rows: 1,
            stagger_rad: 0.0,
        }
    }

    /// Every ball of every row: rows · Z.
    pub fn len(&self) -> usize {
        self.balls_per_row * self.rows
    }

    /// Whether there is no ball (never, for a validated model).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The row (0-based) of element `j`.
    #[inline]
    pub fn row_of(&self, j: usize) -> usize {
        j % self.rows.max(1)
    }

    /// The element of ball `ball` of row `row` (both 0-based).
    #[inline]
    pub fn element(&self, ball: usize, row: usize) -> usize {
        ball * self.rows + row
    }

    /// The elements of row `row` (0-based), ball 1 first.
    #[inline]
    pub fn balls_of_row(&self, row: usize) -> StepBy<Range<usize>> {
        (row.min(self.len())..self.len()).step_by(self.rows.max(1))
    }

    /// Element `j`'s place in the cage without slip (rad): 2π·k/Z for ball k of its row, plus
    /// the stagger on the second row. One row's are the single-row bearing's to the bit.
    #[inline]
    pub fn pitch_offset(&self, j: usize) -> f64 {
        let z = self.balls_per_row.max(1);
        let rows = self.rows.max(1);
        let (row, k) = (j % rows, j / rows);
        let even = TAU * k as f64 / z as f64;
        if row == 0 {
            even
        } else {
            even + self.stagger_rad
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_row_keeps_the_even_spacing_to_the_bit() {
        let l = RowLayout::single(12);
        for j in 0..12 {
            assert_eq!(
                l.pitch_offset(j).to_bits(),
                (TAU * j as f64 / 12.0).to_bits()
            );
            assert_eq!(l.row_of(j), 0);
        }
    }

    #[test]
    fn the_second_row_repeats_the_first_shifted_by_the_stagger() {
        let l = RowLayout {
            balls_per_row: 9,
            rows: 2,
            stagger_rad: 0.1,
        };
        assert_eq!(l.len(), 18);
        assert_eq!(
            l.balls_of_row(1).collect::<Vec<_>>(),
            (1..18).step_by(2).collect::<Vec<_>>()
        );
        for k in 0..9 {
            let (first, second) = (l.element(k, 0), l.element(k, 1));
            assert_eq!((l.row_of(first), l.row_of(second)), (0, 1));
            assert_eq!(first, 2 * k);
            assert_eq!(
                l.pitch_offset(first).to_bits(),
                (TAU * k as f64 / 9.0).to_bits()
            );
            assert!((l.pitch_offset(second) - l.pitch_offset(first) - 0.1).abs() < 1e-15);
        }
    }
}
