//! The getters and setters of the instance, generated from the model's variable table: each value
//! reference is looked up in the table, checked for legality in the current state, and read from
//! the settings or the outputs. A rejected set call changes nothing.

use super::instance::{error, CallError, FmuKind, Instance, MachineState};
use crate::fmu::schema::{lookup, Causality, Kind, VarType, Variability, Variable};
use crate::fmu::FmuModel;

type Row<M> = Variable<<M as FmuModel>::Settings, <M as FmuModel>::Outputs>;

impl<M: FmuModel> Instance<M> {
    fn variable(ty: VarType, vr: u32) -> Result<&'static Row<M>, CallError> {
        lookup(M::VARIABLES, ty, vr)
            .ok_or_else(|| error(format!("unknown value reference {vr} for type {ty:?}")))
    }

    fn refresh_for_get(&mut self) -> Result<(), CallError> {
        if matches!(self.state, MachineState::InitializationMode) && self.dirty {
            self.ensure_model()?;
        }
        // Model Exchange: the importer moves time and states, and outputs follow them.
        // Co-Simulation: the step's outputs stand unless an input changed since; outputs with
        // direct feedthrough then take the inputs set last.
        let inputs_changed = self.inputs_since_step && self.state == MachineState::StepMode;
        if self.kind == FmuKind::ModelExchange || inputs_changed {
            if let Some(m) = &self.model {
                self.outputs = m.outputs_with(&self.settings);
                self.finite_outputs(&self.outputs).map_err(error)?;
            }
        }
        Ok(())
    }

    /// The shared loop of the typed getters: look each value reference up in the table and
    /// read it from the settings (parameters, inputs) or the outputs.
    fn get_values<T>(
        &mut self,
        ty: VarType,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&Kind<M::Settings, M::Outputs>, &M::Settings, &M::Outputs) -> T,
    ) -> Result<(), CallError> {
        self.refresh_for_get()?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = Self::variable(ty, *vr)?;
            *o = read(&v.kind, &self.settings, &self.outputs);
        }
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        self.get_values(VarType::Real, vrs, out, |k, s, o| match k {
            Kind::RealSetting { get, .. } => get(s),
            Kind::RealOutput(get) => get(o),
            Kind::RealConstant(c) => *c,
            _ => unreachable!("Real variables are Real settings or outputs"),
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        self.get_values(VarType::Integer, vrs, out, |k, _, o| match k {
            Kind::IntegerOutput(get) => get(o),
            _ => unreachable!("Integer variables are outputs"),
        })
    }

    /// The Boolean getter, into the C shell's boolean type (an int in FMI 2.0, a byte in 3.0).
    pub fn get_boolean<T: From<bool>>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
    ) -> Result<(), CallError> {
        self.get_values(VarType::Boolean, vrs, out, |k, s, o| {
            T::from(match k {
                Kind::BoolSetting { get, .. } => get(s),
                Kind::BoolOutput(get) => get(o),
                _ => unreachable!("Boolean variables are Boolean settings or outputs"),
            })
        })
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> Result<(), CallError> {
        self.strings.clear();
        for vr in vrs {
            let v = Self::variable(VarType::String, *vr)?;
            if let Kind::StringSetting { get, .. } = v.kind {
                let s = std::ffi::CString::new(get(&self.settings))
                    .map_err(|_| error("value contains a NUL byte"))?;
                self.strings.push(s);
            }
        }
        Ok(())
    }

    /// Legality of setting `v` now.
    fn check_settable(&self, v: &Row<M>) -> Result<(), CallError> {
        match (self.state, v.causality) {
            (_, Causality::Output | Causality::Local) => {
                Err(error(format!("`{}` is computed by the model and cannot be set", v.name)))
            }
            (MachineState::Instantiated | MachineState::InitializationMode, _) => Ok(()),
            (MachineState::StepMode | MachineState::EventMode, Causality::Input) => Ok(()),
            (MachineState::ContinuousTimeMode, Causality::Input) if v.variability == Variability::Continuous => Ok(()),
            (MachineState::ContinuousTimeMode, Causality::Input) => Err(error(format!(
                "the discrete input `{}` can be set only in event mode (state `{}`)",
                v.name,
                self.state.name(self.rules.version)
            ))),
            _ => Err(error(format!(
                "`{}` is a fixed {} and can be set only before initialization mode ends (state `{}`)",
                v.name,
                v.causality.as_str(),
                self.state.name(self.rules.version)
            ))),
        }
    }

    /// Apply a batch of settings to the scratch copy; commit only if every value is valid, so a
    /// rejected call changes nothing. Only the rows the call names are copied between the
    /// scratch copy and the settings (Reals and Booleans without allocating).
    fn set_values<T: Copy>(
        &mut self,
        ty: VarType,
        vrs: &[u32],
        values: &[T],
        apply: impl Fn(&Row<M>, &mut M::Settings, T) -> Result<(), String>,
    ) -> Result<(), CallError> {
        let result = self.try_set(ty, vrs, values, apply);
        let touched = vrs.iter().filter_map(|vr| lookup(M::VARIABLES, ty, *vr));
        if result.is_ok() {
            let params_changed = Self::rows_differ(
                touched.clone(),
                Causality::Parameter,
                &self.trial,
                &self.settings,
            );
            let inputs_changed = Self::rows_differ(
                touched.clone(),
                Causality::Input,
                &self.trial,
                &self.settings,
            );
            // inputs given before the end of initialization change the start state; later
            // ones act at the next step or event and never rebuild the model (that would throw
            // away the importer's continuous states)
            let before_init_end = matches!(
                self.state,
                MachineState::Instantiated | MachineState::InitializationMode
            );
            self.inputs_since_step |= inputs_changed;
            if params_changed || (inputs_changed && before_init_end) {
                self.dirty = true;
            }
            for v in touched {
                copy_setting(v, &self.trial, &mut self.settings);
            }
            if inputs_changed && self.state == MachineState::ContinuousTimeMode {
                if let Some(m) = self.model.as_mut() {
                    m.set_continuous_inputs(&self.settings);
                }
            }
        } else {
            for v in touched {
                copy_setting(v, &self.settings, &mut self.trial);
            }
        }
        result
    }

    /// The checks and writes of a set call, into the scratch copy.
    fn try_set<T: Copy>(
        &mut self,
        ty: VarType,
        vrs: &[u32],
        values: &[T],
        apply: impl Fn(&Row<M>, &mut M::Settings, T) -> Result<(), String>,
    ) -> Result<(), CallError> {
        for (vr, val) in vrs.iter().zip(values.iter()) {
            let v = Self::variable(ty, *vr)?;
            let settable = self.check_settable(v);
            apply(v, &mut self.trial, *val).map_err(|e| error(format!("`{}`: {e}", v.name)))?;
            // an importer may set every input at every step: setting a variable to the value
            // it already has is no change, and allowed whatever the state
            if settable.is_err()
                && !(v.causality == Causality::Input && v.same_setting(&self.trial, &self.settings))
            {
                return settable;
            }
        }
        // each value on its own: the relations between parameters wait for the build, so that
        // the importer may set them in any order
        M::validate(&self.trial, &self.settings, &self.resources).map_err(error)
    }

    /// Do any of `rows` of this causality differ between `a` and `b`?
    fn rows_differ<'a>(
        mut rows: impl Iterator<Item = &'a Row<M>>,
        causality: Causality,
        a: &M::Settings,
        b: &M::Settings,
    ) -> bool {
        rows.any(|v| v.causality == causality && !v.same_setting(a, b))
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallError> {
        let sets_tolerance = vrs.iter().any(|vr| {
            lookup(M::VARIABLES, VarType::Real, *vr)
                .is_some_and(|v| Some(v.name) == M::TOLERANCE_VARIABLE)
        });
        self.set_values(VarType::Real, vrs, values, |v, s, x| {
            if !x.is_finite() {
                return Err(format!("value {x} is not finite"));
            }
            v.check_range(x)?;
            match v.kind {
                Kind::RealSetting { set, .. } => {
                    set(s, x);
                    Ok(())
                }
                _ => Err("not a Real parameter or input".into()),
            }
        })?;
        self.tolerance_explicit |= sets_tolerance;
        Ok(())
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), CallError> {
        self.set_values(VarType::Integer, vrs, values, |_, _, _| {
            Err("not settable".into())
        })
    }

    /// The Boolean setter, from the C shell's boolean type (anything but zero is true).
    pub fn set_boolean<T: Copy + PartialEq + Default>(
        &mut self,
        vrs: &[u32],
        values: &[T],
    ) -> Result<(), CallError> {
        self.set_values(VarType::Boolean, vrs, values, |v, s, b| match v.kind {
            Kind::BoolSetting { set, .. } => {
                set(s, b != T::default());
                Ok(())
            }
            _ => Err("not a Boolean parameter or input".into()),
        })
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), CallError> {
        self.set_values(VarType::String, vrs, values, |v, s, t| match v.kind {
            Kind::StringSetting { set, .. } => {
                if t.is_empty() {
                    return Err("empty file name".into());
                }
                set(s, t);
                Ok(())
            }
            _ => Err("not a String parameter".into()),
        })
    }
}

/// Copy one setting of the table from `from` to `to` (a String only if it differs, so that
/// copying an unchanged one allocates nothing).
fn copy_setting<S, O>(v: &Variable<S, O>, from: &S, to: &mut S) {
    match v.kind {
        Kind::RealSetting { get, set } => set(to, get(from)),
        Kind::BoolSetting { get, set } => set(to, get(from)),
        Kind::StringSetting { get, set } if get(from) != get(to) => set(to, get(from)),
        _ => {}
    }
}
