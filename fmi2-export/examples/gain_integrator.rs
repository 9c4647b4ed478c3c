//! The smallest complete FMU of this export layer, and the model its state-machine tests drive
//! (`tests/state_machine.rs`): y = gain u + acc, acc' = u. One variable list (the [`layout!`]),
//! one [`Model`] impl, one `export_fmi2_cs!` line. `cargo build -p fmi2-export --example
//! gain_integrator` builds it as an FMU binary (a cdylib).
//!
//! The model misbehaves on request, so that the tests reach the export layer's error paths:
//! u = 13 makes doStep panic, u = 666 makes it discard.

use fmi2_export::*;

layout! {
    /// The value references of every variable.
    pub struct Layout(t) {
        gain: Vr = t.parameter("gain", None, 2.0, (Some(0.0), Some(100.0)), "Gain; must be > 0"),
        // The general form of a declaration, here a tunable Integer.
        count: Vr = t.push(Variable {
            start: Some(3.0),
            min: Some(0.0),
            max: Some(10.0),
            ..Variable::new(
                "count",
                "An integer",
                Causality::Parameter,
                Variability::Tunable,
                Some(Initial::Exact),
                VarType::Integer,
            )
        }),
        flag: Vr = t.boolean_parameter("flag", true, "A flag"),
        u: Vr = t.input(
            "u",
            None,
            0.0,
            UNBOUNDED,
            "Input (13 makes the model panic, 666 makes it discard)",
        ),
        y: Vr = t.output("y", None, &[u], "gain u + acc"),
        acc: Vr = t.output("acc", None, &[], "Integral of u"),
    }
}

#[derive(Clone)]
pub struct GainIntegrator {
    pub vr: Layout,
}

impl GainIntegrator {
    pub fn new() -> (ModelInfo, Self) {
        let mut t = VariableTable::new();
        let vr = Layout::declare(&mut t);
        let info = ModelInfo::new("GainIntegrator", "Export-layer test model", t);
        (info, GainIntegrator { vr })
    }

    fn write_outputs(&self, acc: f64, v: &mut Values) {
        v[self.vr.y] = v[self.vr.gain] * v[self.vr.u] + acc;
        v[self.vr.acc] = acc;
    }
}

impl Model for GainIntegrator {
    /// The integral of u.
    type Running = f64;

    fn describe(_: Option<&std::path::Path>) -> Result<(ModelInfo, Self), String> {
        Ok(Self::new())
    }

    fn initialize(&self, v: &mut Values, _: Start) -> Result<f64, String> {
        if v[self.vr.gain] == 0.0 {
            return Err("parameter \"gain\" = 0 is outside its allowed range (0, 100]".into());
        }
        self.write_outputs(0.0, v);
        Ok(0.0)
    }

    fn do_step(&self, acc: &mut f64, v: &mut Values, step: Step) -> StepOutcome {
        let u = v[self.vr.u];
        if u == 13.0 {
            panic!("unlucky input");
        }
        if u == 666.0 {
            return StepOutcome::Discard("the input is evil".into());
        }
        *acc += u * step.h;
        self.write_outputs(*acc, v);
        StepOutcome::Done
    }

    fn update_outputs(&self, acc: &mut f64, v: &mut Values) {
        self.write_outputs(*acc, v);
    }

    fn save_state(&self, acc: &f64, out: &mut Vec<f64>) {
        out.push(*acc);
    }

    fn restore_state(&self, _: Option<&f64>, _: &Values, d: &[f64]) -> Result<f64, String> {
        match d {
            [a] => Ok(*a),
            _ => Err(format!("expected 1 value, got {}", d.len())),
        }
    }
}

export_fmi2_cs!(GainIntegrator);
