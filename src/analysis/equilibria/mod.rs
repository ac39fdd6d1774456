//! The slipping equilibrium and its stability (the eigenvalues every other
//! tool starts from), and the Hopf curve mu_H(v) where it loses stability
//! to a small slip cycle.

pub(super) mod equilibrium;
pub(super) mod hopf;

pub use equilibrium::{contact_held_eigenvalues, contact_held_max_real, equilibrium, Equilibrium};
pub use hopf::{hopf_mu, hopf_point, Criticality, HopfCurve, HopfPoint};
