//! The N-story base-isolated shear building of the paper's eq. (1) (SPEC section 1).
//!
//! Floor 1 is the isolation layer; story i joins floor i-1 to floor i (floor 0 is the ground)
//! with stiffness k_i and damping c_i, so K and C are the usual tridiagonal matrices:
//!
//! ```text
//! M x'' + C x' + K x = G f - M 1 ag,   G = [-1, 0, ..., 0]^T
//! ```

use crate::params::{non_negative, positive, within, InvalidParameter};
use nalgebra::{DMatrix, SymmetricEigen};
use serde::Deserialize;

/// The largest number of stories a structure file may have.
pub const MAX_STORIES: usize = 50;

/// The paper's four-story lab model, the built-in default (section IV.D; these values rebuild
/// its Ms, Ks and Cs entry by entry).
pub const FOUR_STORY_LAB_TOML: &str = include_str!("../../structures/four_story_lab.toml");

#[derive(Clone, Debug, PartialEq)]
pub struct ShearBuilding {
    /// Floor masses [kg], floor 1 first.
    pub m: Vec<f64>,
    /// Story stiffnesses [N/m]; k[0] is the isolation layer.
    pub k: Vec<f64>,
    /// Story damping [N s/m]; c[0] is the isolation layer.
    pub c: Vec<f64>,
}

/// A structure description file (TOML): `name`, `description`, arrays `m`, `k`, `c`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StructureFile {
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub m: Vec<f64>,
    pub k: Vec<f64>,
    pub c: Vec<f64>,
}

impl StructureFile {
    pub fn parse(text: &str) -> Result<StructureFile, String> {
        let f: StructureFile = toml::from_str(text).map_err(|e| format!("structure file: {e}"))?;
        f.building()
            .map_err(|e| format!("structure file \"{}\": {e}", f.name))?;
        Ok(f)
    }

    pub fn four_story_lab() -> StructureFile {
        StructureFile::parse(FOUR_STORY_LAB_TOML).expect("the built-in structure file is valid")
    }

    pub fn building(&self) -> Result<ShearBuilding, InvalidParameter> {
        ShearBuilding::new(self.m.clone(), self.k.clone(), self.c.clone())
    }
}

impl ShearBuilding {
    /// A checked building: 1..=MAX_STORIES stories, m > 0, k > 0, c >= 0, equal lengths.
    pub fn new(m: Vec<f64>, k: Vec<f64>, c: Vec<f64>) -> Result<Self, InvalidParameter> {
        within(
            "N (number of stories)",
            m.len() as f64,
            1.0,
            MAX_STORIES as f64,
        )?;
        for (name, v) in [("k", &k), ("c", &c)] {
            if v.len() != m.len() {
                return Err(InvalidParameter {
                    name: format!("{name} (length)"),
                    value: v.len() as f64,
                    allowed: format!("[{0}, {0}] (one entry per story, as m has)", m.len()),
                });
            }
        }
        let b = ShearBuilding { m, k, c };
        b.validate()?;
        Ok(b)
    }

    pub fn four_story_lab() -> Self {
        StructureFile::four_story_lab().building().expect("valid")
    }

    pub fn validate(&self) -> Result<(), InvalidParameter> {
        for i in 0..self.stories() {
            positive(&format!("m[{}]", i + 1), self.m[i])?;
            positive(&format!("k[{}]", i + 1), self.k[i])?;
            non_negative(&format!("c[{}]", i + 1), self.c[i])?;
        }
        Ok(())
    }

    pub fn stories(&self) -> usize {
        self.m.len()
    }

    fn tridiagonal(story: &[f64]) -> DMatrix<f64> {
        let n = story.len();
        DMatrix::from_fn(n, n, |i, j| {
            if i == j {
                story[i] + story.get(i + 1).copied().unwrap_or(0.0)
            } else if j == i + 1 {
                -story[j]
            } else if i == j + 1 {
                -story[i]
            } else {
                0.0
            }
        })
    }

    pub fn stiffness_matrix(&self) -> DMatrix<f64> {
        Self::tridiagonal(&self.k)
    }

    pub fn damping_matrix(&self) -> DMatrix<f64> {
        Self::tridiagonal(&self.c)
    }

    /// Undamped natural frequencies [Hz], ascending: eigenvalues of M^-1/2 K M^-1/2.
    pub fn modal_frequencies_hz(&self) -> Vec<f64> {
        let k = self.stiffness_matrix();
        let n = self.stories();
        let s = DMatrix::from_fn(n, n, |i, j| k[(i, j)] / (self.m[i] * self.m[j]).sqrt());
        let mut w: Vec<f64> = SymmetricEigen::new(s)
            .eigenvalues
            .iter()
            .map(|l| l.sqrt() / (2.0 * std::f64::consts::PI))
            .collect();
        w.sort_by(f64::total_cmp);
        w
    }

    /// Story forces (C x' + K x)_i acting on floor i, without allocating.
    #[inline]
    pub fn restoring_force(&self, i: usize, x: &[f64], xd: &[f64]) -> f64 {
        let below = |v: &[f64]| if i == 0 { 0.0 } else { v[i - 1] };
        let mut f = self.k[i] * (x[i] - below(x)) + self.c[i] * (xd[i] - below(xd));
        if i + 1 < self.stories() {
            f -= self.k[i + 1] * (x[i + 1] - x[i]) + self.c[i + 1] * (xd[i + 1] - xd[i]);
        }
        f
    }
}
