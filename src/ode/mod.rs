//! Generic ODE machinery: the problem trait, the Dormand–Prince 5(4) stepper with dense output,
//! and root finding of event functions on the interpolant. Knows nothing of the shift robot.

mod dopri5;
mod roots;

pub use dopri5::{Dopri5, SolverError, Stats, Tolerances};
pub use roots::brent_root;

/// An ODE `y' = f(t, y)` of fixed dimension `N`. The right-hand side fills a caller buffer and
/// may fail with a data-carrying error (for example: the state left the model's domain).
pub trait OdeSystem<const N: usize> {
    type Error;
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) -> Result<(), Self::Error>;
}
