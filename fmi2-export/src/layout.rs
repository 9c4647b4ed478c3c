//! [`layout!`](crate::layout): a model's variables declared in one list.

/// Declare a model's layout (the value references of its variables) and the function that adds
/// those variables to a [`VariableTable`](crate::VariableTable), in one list. Each entry is a
/// field, its type ([`Vr`](crate::Vr), [`VrRange`](crate::VrRange) or another layout) and the
/// table call that declares the variable: name, unit, start, range and description in one place.
///
/// ```
/// use fmi2_export::{layout, VariableTable, Vr, NON_NEGATIVE};
///
/// layout! {
///     /// The value references of a gain.
///     pub struct Layout(t, default_gain: f64) {
///         gain: Vr = t.parameter("gain", None, default_gain, NON_NEGATIVE, "Gain"),
///         u: Vr = t.input("u", None, 0.0, (None, None), "Input"),
///         /// An entry may use the fields above it.
///         y: Vr = t.output("y", None, &[u], "gain u"),
///     }
/// }
///
/// let mut t = VariableTable::new();
/// let vr = Layout::declare(&mut t, 2.0);
/// assert_eq!((vr.gain, vr.y), (Vr(0), Vr(2)));
/// ```
///
/// This expands to the struct (every field `pub`; `Clone` and `Debug` derived) and
/// `Layout::declare(t: &mut VariableTable, default_gain: f64) -> Layout`, which runs the calls in
/// the order written: the order of the list is the value-reference order and the XML order.
#[macro_export]
macro_rules! layout {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident ( $t:ident $(, $arg:ident : $argty:ty)* $(,)? ) {
            $( $(#[$fmeta:meta])* $field:ident : $fty:ty = $init:expr ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Debug)]
        $vis struct $name {
            $( $(#[$fmeta])* pub $field: $fty, )*
        }

        impl $name {
            /// Add these variables to the table in the order listed (the value-reference order)
            /// and return their value references.
            // one argument per quantity the table is sized by (a model may need many)
            #[allow(clippy::too_many_arguments)]
            $vis fn declare($t: &mut $crate::VariableTable $(, $arg: $argty)*) -> Self {
                $( let $field: $fty = $init; )*
                Self { $( $field ),* }
            }
        }
    };
}
