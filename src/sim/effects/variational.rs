//! The first variational equations as an effect (for monodromy matrices).
