//! The vendored rapier's LU factorization and solve (`MassMatrixFactorization`, used for every
//! `M⁻¹·Jᵀ` of the constraint solver and for the free accelerations) are written without bounds
//! checks and, in the solve, two columns at a time (vendor/rapier3d-f64/PATCHES.md, patch 7).
//! That rewrite must not change a single bit: every simulation of haul depends on it (the
//! decision snapshots and the long pivot missions change outcome on a rounding difference,
//! PATCHES.md patch 1). This test compares the factorization's solves with the plain
//! column-by-column algorithm it replaced, written out here, by `to_bits()`, on odd and even
//! dimensions, with pivoting, and with right-hand sides that have exact zeros (the skipped
//! columns) and signed zeros.

use nalgebra::{DMatrix, DVector};
use rapier3d_f64::dynamics::MassMatrixFactorization;

/// The reference: right-looking LU with partial pivoting, then the permuted unit-lower and upper
/// solves, column by column with the exact-zero skips (the form before patch 7).
fn reference_solve(a: &DMatrix<f64>, b: &DVector<f64>) -> Option<Vec<f64>> {
    let n = a.nrows();
    let mut f: Vec<f64> = a.iter().copied().collect(); // column-major
    let mut perm: Vec<usize> = (0..n).collect();
    for j in 0..n {
        let mut p = j;
        let mut best = f[j * n + j].abs();
        for i in j + 1..n {
            if f[j * n + i].abs() > best {
                best = f[j * n + i].abs();
                p = i;
            }
        }
        if best == 0.0 {
            continue;
        }
        if p != j {
            perm.swap(p, j);
            for c in 0..n {
                f.swap(c * n + p, c * n + j);
            }
        }
        let inv = 1.0 / f[j * n + j];
        for i in j + 1..n {
            f[j * n + i] *= inv;
        }
        for c in j + 1..n {
            let ajc = f[c * n + j];
            if ajc != 0.0 {
                for i in j + 1..n {
                    f[c * n + i] -= f[j * n + i] * ajc;
                }
            }
        }
    }
    let mut x: Vec<f64> = perm.iter().map(|&p| b[p]).collect();
    for j in 0..n {
        let yj = x[j];
        if yj != 0.0 {
            for i in j + 1..n {
                x[i] -= f[j * n + i] * yj;
            }
        }
    }
    for j in (0..n).rev() {
        let d = f[j * n + j];
        if d == 0.0 {
            return None;
        }
        let xj = x[j] / d;
        x[j] = xj;
        if xj != 0.0 {
            for i in 0..j {
                x[i] -= f[j * n + i] * xj;
            }
        }
    }
    Some(x)
}

/// A small deterministic generator (xorshift64*), values in [-1, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (v >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

#[test]
fn lu_solves_equal_the_column_by_column_form_bit_for_bit() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut compared = 0;
    for n in 1..=20 {
        for trial in 0..6 {
            // Symmetric positive-definite (a mass matrix) for even trials, a general matrix
            // (pivoting: the semi-implicit Coriolis matrix is not symmetric) for odd ones.
            let r = DMatrix::from_fn(n, n, |_, _| rng.next());
            let a = if trial % 2 == 0 {
                &r * r.transpose() + DMatrix::identity(n, n) * 0.1
            } else {
                r.clone()
            };
            let mut fact = MassMatrixFactorization::new();
            fact.factor_lu(&a);
            for rhs in 0..4 {
                let b = DVector::from_fn(n, |i, _| match rhs {
                    // a unit vector (a motor's or a limit's jacobian)
                    0 => f64::from(u8::from(i == n / 2)),
                    // zeros on every other entry, one of them negative zero
                    1 if i % 2 == 1 => {
                        if i == 1 {
                            -0.0
                        } else {
                            0.0
                        }
                    }
                    _ => rng.next(),
                });
                let Some(want) = reference_solve(&a, &b) else {
                    continue;
                };
                let mut got = b.clone();
                assert!(fact.solve_mut(&mut got), "n = {n}: singular?");
                for i in 0..n {
                    assert_eq!(
                        got[i].to_bits(),
                        want[i].to_bits(),
                        "n = {n}, trial {trial}, rhs {rhs}, entry {i}: {} against {}",
                        got[i],
                        want[i]
                    );
                }
                compared += 1;
            }
        }
    }
    assert!(compared > 400, "only {compared} solves compared");
}
