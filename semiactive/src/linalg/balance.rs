use nalgebra::DMatrix;

/// Diagonal balancing (nalgebra's modified Parlett-Reinsch with 2-norms, radix 2, no
/// permutations): returns `D^-1 M D` and `d`. A similarity, so eigenvalues are unchanged; it
/// equalizes row and column norms so that the QR algorithm and the Riccati solver see a matrix
/// of moderate norm. (Replaced a hand-written 1-norm version; the designs moved by ~1e-13
/// relative, inside every SciPy check's tolerance.)
pub fn balance(m: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let mut b = m.clone();
    let d = nalgebra::linalg::balancing::balance_parlett_reinsch(&mut b);
    (b, d.iter().copied().collect())
}
