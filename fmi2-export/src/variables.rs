//! The variable table: the single source of truth for a model's variables. The generated
//! modelDescription.xml, the value-reference dispatch of fmi2Get*/fmi2Set*, the setability rules of
//! the state machine and the range checks all read this table and nothing else.
//!
//! Value reference = index into the table = index into the instance's value vector, so dispatch is
//! a bounds check and an array access.

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The FMI base type of a variable. All values are held as f64 inside the instance (exact for
/// integers up to 2^53), the type decides which fmi2Get/Set function may address them.
#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Real {
        unit: Option<&'static str>,
    },
    Integer,
    Boolean,
    /// Index into [`ModelInfo::enumerations`].
    Enumeration {
        type_name: &'static str,
    },
}

impl VarType {
    pub fn name(&self) -> &'static str {
        match self {
            VarType::Real { .. } => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::Enumeration { .. } => "Enumeration",
        }
    }
}

#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub var_type: VarType,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For outputs: the value references of the inputs it depends on directly (feedthrough).
    /// `Some(vec![])` declares no direct dependency.
    pub dependencies: Option<Vec<u32>>,
}

impl Variable {
    /// The start value held by a new instance (0 where none is declared).
    pub fn initial_value(&self) -> f64 {
        self.start.unwrap_or(0.0)
    }

    /// A description of the allowed range, for error messages: "[0, 1.25]", "(0, inf)" style.
    pub fn range_text(&self) -> String {
        let lo = self.min.map_or("-inf".to_string(), |v| format!("{v}"));
        let hi = self.max.map_or("inf".to_string(), |v| format!("{v}"));
        format!("[{lo}, {hi}]")
    }

    /// Whether `value` is allowed by the declared min/max (and, for integers, is integral).
    pub fn accepts(&self, value: f64) -> bool {
        if !value.is_finite() {
            return false;
        }
        if self.min.is_some_and(|lo| value < lo) || self.max.is_some_and(|hi| value > hi) {
            return false;
        }
        !matches!(
            self.var_type,
            VarType::Integer | VarType::Enumeration { .. }
        ) || value.fract() == 0.0
    }
}

/// An enumeration type (`<TypeDefinitions><SimpleType><Enumeration>`).
#[derive(Clone, Debug)]
pub struct EnumerationType {
    pub name: &'static str,
    pub description: &'static str,
    /// (item name, value, description)
    pub items: Vec<(&'static str, i32, &'static str)>,
}

/// A unit in SI base units: exponents of kg, m, s, A (the only ones these models need).
#[derive(Clone, Copy, Debug)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
}

/// The variables of one model, in value-reference order, built with the `add_*` methods which
/// return the value reference (= index) of what they added.
#[derive(Clone, Debug, Default)]
pub struct VariableTable {
    pub vars: Vec<Variable>,
}

/// A contiguous range of value references `first .. first + len` (an array variable `name[1..len]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VrRange {
    pub first: u32,
    pub len: u32,
}

impl VrRange {
    pub fn vr(&self, i: usize) -> u32 {
        debug_assert!(i < self.len as usize);
        self.first + i as u32
    }
    pub fn index(&self, i: usize) -> usize {
        self.vr(i) as usize
    }
    pub fn indices(&self) -> std::ops::Range<usize> {
        self.first as usize..(self.first + self.len) as usize
    }
}

impl VariableTable {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn len(&self) -> usize {
        self.vars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    pub fn find(&self, name: &str) -> Option<u32> {
        self.vars
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }

    pub fn push(&mut self, var: Variable) -> u32 {
        assert!(
            self.find(&var.name).is_none(),
            "duplicate variable name {}",
            var.name
        );
        self.vars.push(var);
        (self.vars.len() - 1) as u32
    }

    /// A Real parameter (fixed unless `tunable`) with start value and optional range.
    pub fn parameter(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        start: f64,
        range: (Option<f64>, Option<f64>),
        description: &str,
    ) -> u32 {
        self.push(Variable {
            name: name.to_string(),
            description: description.to_string(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            var_type: VarType::Real { unit },
            start: Some(start),
            min: range.0,
            max: range.1,
            dependencies: None,
        })
    }

    /// An array of Real parameters `name[1..]`, one per entry of `starts`.
    pub fn parameter_array(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        starts: &[f64],
        range: (Option<f64>, Option<f64>),
        description: impl Fn(usize) -> String,
    ) -> VrRange {
        let first = self.vars.len() as u32;
        for (i, &s) in starts.iter().enumerate() {
            self.parameter(
                &format!("{name}[{}]", i + 1),
                unit,
                s,
                range,
                &description(i + 1),
            );
        }
        VrRange {
            first,
            len: starts.len() as u32,
        }
    }

    /// A Boolean fixed parameter.
    pub fn boolean_parameter(&mut self, name: &str, start: bool, description: &str) -> u32 {
        self.push(Variable {
            name: name.to_string(),
            description: description.to_string(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            var_type: VarType::Boolean,
            start: Some(if start { 1.0 } else { 0.0 }),
            min: None,
            max: None,
            dependencies: None,
        })
    }

    /// An enumeration fixed parameter; its range is the enumeration's items.
    pub fn enum_parameter(
        &mut self,
        name: &str,
        ty: &EnumerationType,
        start: i32,
        description: &str,
    ) -> u32 {
        let lo = ty.items.iter().map(|i| i.1).min().unwrap_or(0);
        let hi = ty.items.iter().map(|i| i.1).max().unwrap_or(0);
        self.push(Variable {
            name: name.to_string(),
            description: description.to_string(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            var_type: VarType::Enumeration { type_name: ty.name },
            start: Some(start as f64),
            min: Some(lo as f64),
            max: Some(hi as f64),
            dependencies: None,
        })
    }

    /// A continuous Real input with start value.
    pub fn input(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        start: f64,
        description: &str,
    ) -> u32 {
        self.push(Variable {
            name: name.to_string(),
            description: description.to_string(),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            var_type: VarType::Real { unit },
            start: Some(start),
            min: None,
            max: None,
            dependencies: None,
        })
    }

    /// An array of continuous Real inputs `name[1..=n]`, start 0.
    pub fn input_array(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        n: usize,
        description: impl Fn(usize) -> String,
    ) -> VrRange {
        let first = self.vars.len() as u32;
        for i in 1..=n {
            self.input(&format!("{name}[{i}]"), unit, 0.0, &description(i));
        }
        VrRange {
            first,
            len: n as u32,
        }
    }

    /// A continuous Real output; `dependencies` lists the inputs it feeds through from.
    pub fn output(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        dependencies: Vec<u32>,
        description: &str,
    ) -> u32 {
        self.push(Variable {
            name: name.to_string(),
            description: description.to_string(),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            var_type: VarType::Real { unit },
            start: None,
            min: None,
            max: None,
            dependencies: Some(dependencies),
        })
    }

    pub fn output_array(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        n: usize,
        dependencies: &[u32],
        description: impl Fn(usize) -> String,
    ) -> VrRange {
        let first = self.vars.len() as u32;
        for i in 1..=n {
            self.output(
                &format!("{name}[{i}]"),
                unit,
                dependencies.to_vec(),
                &description(i),
            );
        }
        VrRange {
            first,
            len: n as u32,
        }
    }

    /// A calculated parameter (computed at initialization from the parameters).
    pub fn calculated_parameter(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        description: &str,
    ) -> u32 {
        self.push(Variable {
            name: name.to_string(),
            description: description.to_string(),
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Calculated),
            var_type: VarType::Real { unit },
            start: None,
            min: None,
            max: None,
            dependencies: None,
        })
    }

    /// The start values of every variable, in value-reference order.
    pub fn start_values(&self) -> Vec<f64> {
        self.vars.iter().map(Variable::initial_value).collect()
    }
}
