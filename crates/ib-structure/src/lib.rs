//! Lagrangian structures: points, topology, elastic energies and forces.
