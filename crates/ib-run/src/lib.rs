//! Time stepping, scene plan, case files, output and diagnostics.
