//! Bifurcation analysis (see the analysis issue).
