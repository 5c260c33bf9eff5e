//! The floor of any exact stepper of BallScrewEHSA, for the benchmarks
//! (benches/fmi.rs, examples/bench_dostep.rs): the 4x4 state map of
//! (z, v, sin, cos) and the load energy's quadratic form, x' = Phi x and
//! E += x^T G x, in plain arrays. fmi2DoStep does this plus the FMI layer
//! (checks, time, state check) and the model's glue.

/// One update of the floor.
pub fn bare_update(phi: &[[f64; 4]; 4], gram: &[[f64; 4]; 4], x: &mut [f64; 4], energy: &mut f64) {
    let mut next = [0.0; 4];
    let mut quadratic = 0.0;
    for i in 0..4 {
        let (mut row, mut g) = (0.0, 0.0);
        for j in 0..4 {
            row += phi[i][j] * x[j];
            g += gram[i][j] * x[j];
        }
        next[i] = row;
        quadratic += x[i] * g;
    }
    *x = next;
    *energy += quadratic;
}

/// A rotation-like `Phi` (the state stays bounded) and a small `G`.
pub fn matrices() -> ([[f64; 4]; 4], [[f64; 4]; 4]) {
    let (c, s) = (0.999_999_5f64, 0.001f64);
    let phi = [[c, s, 0.0, 0.0], [-s, c, 0.0, 0.0], [0.0, 0.0, c, s], [0.0, 0.0, -s, c]];
    let gram = [[1e-3, 0.0, 0.0, 0.0], [0.0, 1e-3, 0.0, 0.0], [0.0; 4], [0.0; 4]];
    (phi, gram)
}
