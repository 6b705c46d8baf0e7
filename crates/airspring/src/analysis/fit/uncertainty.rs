//! Standard errors and correlations of fitted values: from the Jacobian of the
//! residuals at the optimum (central differences, one-sided at a bound), the
//! approximate covariance `s² (JᵀJ)⁻¹` with `s² = Σr²/(m − p)`.
//!
//! `(JᵀJ)⁻¹` comes from nalgebra's singular value decomposition of `J` with its
//! columns scaled to unit length (the parameters' units differ by orders of
//! magnitude, and whether the data determine them must not depend on the units):
//! `(JᵀJ)⁻¹ = D V Σ⁻² Vᵀ D`. When the columns are (nearly) dependent there is no
//! covariance: the fit reports which parameters the data do not determine
//! ([`UncertaintyError::Undetermined`]) instead of standard errors.

use nalgebra::{DMatrix, DVector};

use super::residuals::{describe, sum_of_squares, Residual};
use super::FitProblem;

/// Below this ratio of the smallest to the largest singular value of the scaled
/// Jacobian (a condition number of `JᵀJ` above 1e12) the covariance is taken as
/// undetermined: the Jacobian's finite differences are good to a few digits only.
const MIN_SINGULAR_VALUE_RATIO: f64 = 1e-6;

/// A parameter counts as one the data do not determine if its share of the
/// weakest direction (a component of the last right singular vector) exceeds this.
const UNDETERMINED_SHARE: f64 = 0.1;

/// Why a fit has no standard errors.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UncertaintyError {
    /// As many parameters as data values: nothing left to estimate the noise.
    #[error("{values} data value(s) leave no degrees of freedom for {params} parameter(s)")]
    NoDegreesOfFreedom {
        /// Data values (residuals).
        values: usize,
        /// Fitted parameters.
        params: usize,
    },
    /// A run for the Jacobian failed or gave a value that is not finite.
    #[error("the Jacobian by `{parameter}` could not be computed: {reason}")]
    Jacobian {
        /// The parameter whose column failed.
        parameter: &'static str,
        /// Why.
        reason: String,
    },
    /// The data do not determine these parameters (they do not move the residuals,
    /// or move them only together with others).
    #[error(
        "the data do not determine {parameters} (the scaled Jacobian's smallest singular value is {ratio:.1e} of its largest)"
    )]
    Undetermined {
        /// The parameters' names, comma-separated.
        parameters: String,
        /// Smallest over largest singular value.
        ratio: f64,
    },
}

/// Standard errors and correlations, or why there are none.
pub(super) struct Uncertainty {
    pub std_error: Vec<Option<f64>>,
    pub correlation: Option<Vec<Vec<f64>>>,
    pub unavailable: Option<UncertaintyError>,
}

/// The uncertainty of the fitted values `x` with residuals `r0`.
pub(super) fn uncertainty(problem: &FitProblem, x: &[f64], r0: &[Residual]) -> Uncertainty {
    let n = x.len();
    match covariance(problem, x, r0) {
        Ok(cov) => {
            let se: Vec<f64> = (0..n).map(|i| cov[(i, i)].sqrt()).collect();
            let correlation = (0..n)
                .map(|a| (0..n).map(|b| cov[(a, b)] / (se[a] * se[b])).collect())
                .collect();
            Uncertainty {
                std_error: se.into_iter().map(Some).collect(),
                correlation: Some(correlation),
                unavailable: None,
            }
        }
        Err(e) => Uncertainty {
            std_error: vec![None; n],
            correlation: None,
            unavailable: Some(e),
        },
    }
}

/// `s² (JᵀJ)⁻¹` at `x`.
fn covariance(
    problem: &FitProblem,
    x: &[f64],
    r0: &[Residual],
) -> Result<DMatrix<f64>, UncertaintyError> {
    let (m, n) = (r0.len(), x.len());
    if m <= n {
        return Err(UncertaintyError::NoDegreesOfFreedom {
            values: m,
            params: n,
        });
    }
    let jac = jacobian(problem, x)?;
    let names: Vec<&str> = problem.parameters.iter().map(|p| p.name()).collect();
    let s2 = sum_of_squares(r0) / (m - n) as f64;
    Ok(inverse_normal_matrix(&jac, &names)? * s2)
}

/// `(JᵀJ)⁻¹`, or the parameters (`names`, one a column) it leaves undetermined.
fn inverse_normal_matrix(
    jac: &DMatrix<f64>,
    names: &[&str],
) -> Result<DMatrix<f64>, UncertaintyError> {
    let n = jac.ncols();
    let names = |pick: &dyn Fn(usize) -> bool| {
        (0..n)
            .filter(|&j| pick(j))
            .map(|j| names[j])
            .collect::<Vec<_>>()
            .join(", ")
    };
    let norms: Vec<f64> = jac.column_iter().map(|c| c.norm()).collect();
    if norms.contains(&0.0) {
        return Err(UncertaintyError::Undetermined {
            parameters: names(&|j| norms[j] == 0.0),
            ratio: 0.0,
        });
    }
    let scale = DVector::from_iterator(n, norms.iter().map(|c| 1.0 / c));
    let scaled = jac * DMatrix::from_diagonal(&scale);
    let svd = scaled.svd(false, true);
    let v_t = svd.v_t.as_ref().expect("the SVD was asked for Vᵀ");
    let sigma = &svd.singular_values;
    let (weakest, sigma_min) = sigma
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("at least one parameter");
    let ratio = sigma_min / sigma.max();
    // A NaN ratio (a non-finite Jacobian is refused before) counts as singular too.
    if ratio.is_nan() || ratio < MIN_SINGULAR_VALUE_RATIO {
        let direction = v_t.row(weakest);
        return Err(UncertaintyError::Undetermined {
            parameters: names(&|j| direction[j].abs() > UNDETERMINED_SHARE),
            ratio,
        });
    }
    // (JsᵀJs)⁻¹ = V Σ⁻² Vᵀ, then back to the parameters' units.
    let inv_sigma2 = DMatrix::from_diagonal(&sigma.map(|s| 1.0 / (s * s)));
    let inv_scaled = v_t.transpose() * inv_sigma2 * v_t;
    let d = DMatrix::from_diagonal(&scale);
    Ok(d.clone() * inv_scaled * d)
}

/// `∂rᵢ/∂xⱼ` by central differences of `jacobian_step_rel` of each value (of its
/// bound range if it is 0), one-sided where a step would leave the bounds.
fn jacobian(problem: &FitProblem, x: &[f64]) -> Result<DMatrix<f64>, UncertaintyError> {
    let n = x.len();
    let mut columns = Vec::with_capacity(n);
    for j in 0..n {
        let parameter = problem.parameters[j].name();
        let (lo, hi) = problem.bounds[j];
        let h = problem.options.jacobian_step_rel * if x[j] != 0.0 { x[j].abs() } else { hi - lo };
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[j] = (x[j] + h).min(hi);
        xm[j] = (x[j] - h).max(lo);
        let run = |at: &[f64]| {
            problem
                .residuals(at)
                .map_err(|(i, e)| UncertaintyError::Jacobian {
                    parameter,
                    reason: format!(
                        "{}: the simulation failed: {e}",
                        describe(&problem.data.points[i])
                    ),
                })
        };
        let (rp, rm) = (run(&xp)?, run(&xm)?);
        let dx = xp[j] - xm[j];
        let column: Vec<f64> = rp
            .iter()
            .zip(&rm)
            .map(|(p, m)| (p.relative - m.relative) / dx)
            .collect();
        if let Some(i) = column.iter().position(|v| !v.is_finite()) {
            return Err(UncertaintyError::Jacobian {
                parameter,
                reason: format!("its entry for data row {} is not finite", rp[i].row),
            });
        }
        columns.push(DVector::from_vec(column));
    }
    Ok(DMatrix::from_columns(&columns))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_inverse_normal_matrix_of_a_small_jacobian() {
        // JᵀJ = [[2, 1], [1, 5]], its inverse [[5, −1], [−1, 2]] / 9.
        let jac = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 2.0, 1.0, 1.0]);
        let inv = inverse_normal_matrix(&jac, &["a", "b"]).unwrap();
        let want = DMatrix::from_row_slice(2, 2, &[5.0, -1.0, -1.0, 2.0]) / 9.0;
        assert!((inv - want).abs().max() < 1e-14);
        // Columns of very different scale (units) are no singularity.
        let jac = DMatrix::from_row_slice(3, 2, &[1e6, 0.0, 0.0, 2e-6, 1e6, 1e-6]);
        assert!(inverse_normal_matrix(&jac, &["a", "b"]).is_ok());
    }

    #[test]
    fn dependent_columns_name_the_parameters_they_leave_undetermined() {
        // b moves the residuals only as 2a does; c on its own.
        let jac = DMatrix::from_row_slice(
            4,
            3,
            &[1.0, 2.0, 0.0, 2.0, 4.0, 1.0, 3.0, 6.0, 0.0, 1.0, 2.0, 5.0],
        );
        let e = inverse_normal_matrix(&jac, &["a", "b", "c"]).unwrap_err();
        assert!(
            matches!(&e, UncertaintyError::Undetermined { parameters, .. } if parameters == "a, b"),
            "{e}"
        );
        let zero = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 2.0, 0.0, 3.0, 0.0]);
        let e = inverse_normal_matrix(&zero, &["a", "b"]).unwrap_err();
        assert_eq!(
            e.to_string().split(" (").next(),
            Some("the data do not determine b")
        );
    }
}
