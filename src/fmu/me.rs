//! Model Exchange of the instance: the importer integrates the continuous states, reads the
//! derivatives and event indicators, and applies events through the event update.

use super::instance::{error, CallError, EventInfo, FmuKind, Instance, MachineState, Status};
use crate::fmu::{FmuModel, StepError};

impl<M: FmuModel> Instance<M> {
    fn me_model(&mut self) -> &mut M {
        self.model
            .as_mut()
            .expect("model exists after initialization")
    }

    fn model_error(&mut self, e: StepError) -> CallError {
        match e {
            StepError::Error(m) => {
                self.state = MachineState::Error;
                error(m)
            }
            StepError::Discard(m) => CallError {
                status: Status::Discard,
                text: m,
            },
        }
    }

    /// Enter Event Mode: Model Exchange's, or FMI 3.0 Co-Simulation's between steps (only when
    /// the importer instantiated with `eventModeUsed`).
    pub fn enter_event_mode(&mut self) -> Result<(), CallError> {
        if self.kind == FmuKind::CoSimulation && !self.cs.event_mode_used {
            return Err(error(
                "the importer instantiated this FMU with eventModeUsed = false",
            ));
        }
        self.event_time = self.time;
        self.state = MachineState::EventMode;
        Ok(())
    }

    /// The event update of either interface: Model Exchange applies the event at the current
    /// time and states; Co-Simulation (in Event Mode after a step that stopped at an event)
    /// applies the inputs set in Event Mode.
    pub fn update_discrete_states(&mut self) -> Result<EventInfo, CallError> {
        match self.kind {
            FmuKind::ModelExchange => self.new_discrete_states(),
            FmuKind::CoSimulation => self.serve_step_event().map(|_| EventInfo::default()),
        }
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<(), CallError> {
        self.state = MachineState::ContinuousTimeMode;
        Ok(())
    }

    /// Model Exchange's event update: apply the event at the current time and states.
    fn new_discrete_states(&mut self) -> Result<EventInfo, CallError> {
        let before = self.outputs;
        self.event_time = self.time;
        let m = self
            .model
            .as_mut()
            .expect("model exists after initialization");
        let result = m.update_discrete(&self.settings);
        if let Some(w) = m.take_message() {
            self.push_warning(w);
        }
        let changed = result.map_err(|e| self.model_error(e))?;
        self.outputs = self.me_model().outputs();
        self.log_transitions(&before);
        Ok(EventInfo {
            values_changed: changed,
            ..EventInfo::default()
        })
    }

    /// Co-Simulation event mode (FMI 3.0's event update after a step that stopped
    /// at an event): the model has handled the event; the inputs set in event mode take effect
    /// now, at the event's time.
    fn serve_step_event(&mut self) -> Result<(), CallError> {
        let before = self.outputs;
        let m = self
            .model
            .as_mut()
            .expect("model exists after initialization");
        let result = m.apply_inputs(&self.settings);
        if let Some(w) = m.take_message() {
            self.push_warning(w);
        }
        result.map_err(|e| self.model_error(e))?;
        self.outputs = self.model.as_ref().expect("model exists").outputs();
        self.inputs_since_step = false;
        self.log_transitions(&before);
        Ok(())
    }

    /// The end of an integrator step: `(enter event mode, terminate)`. An event is needed when a
    /// continuous input changed that the model samples at events (the rod position in the active
    /// phase).
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), CallError> {
        let pending = self
            .model
            .as_ref()
            .expect("model exists after initialization")
            .input_event_pending(&self.settings);
        Ok((pending, false))
    }

    pub fn set_time(&mut self, t: f64) -> Result<(), CallError> {
        if !t.is_finite() {
            return Err(error(format!("time = {t} is not finite")));
        }
        // between events time only moves forward; an integrator may step back within the
        // interval since the last event, never before it
        if t < self.event_time - 1e-12 * (1.0 + self.event_time.abs()) {
            return Err(error(format!(
                "time = {t} is before the last event at {}",
                self.event_time
            )));
        }
        self.time = t;
        self.me_model().set_time(t);
        Ok(())
    }

    fn check_nx(n: usize, want: usize, what: &str) -> Result<(), CallError> {
        if n != want {
            return Err(error(format!(
                "{what} has {n} elements, this FMU has {want}"
            )));
        }
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), CallError> {
        Self::check_nx(x.len(), M::STATES, "nx")?;
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(error(format!("state value {v} is not finite")));
        }
        self.me_model().set_states(x);
        Ok(())
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Result<(), CallError> {
        Self::check_nx(out.len(), M::STATES, "nx")?;
        self.ensure_model()?.get_states(out);
        finite_values("state", out)
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Result<(), CallError> {
        Self::check_nx(out.len(), M::STATES, "nx")?;
        out.fill(1.0);
        Ok(())
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Result<(), CallError> {
        Self::check_nx(out.len(), M::STATES, "nx")?;
        let r = self.ensure_model()?.derivatives(out);
        // outside the plate the derivatives do not exist: ask for a smaller step (Discard)
        r.map_err(|m| CallError {
            status: Status::Discard,
            text: m,
        })?;
        finite_values("derivative", out)
    }

    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> Result<(), CallError> {
        Self::check_nx(out.len(), M::EVENT_INDICATORS, "ni")?;
        self.ensure_model()?.event_indicators(out);
        finite_values("event indicator", out)
    }
}

/// A non-finite value is an error, never returned with OK.
fn finite_values(what: &str, v: &[f64]) -> Result<(), CallError> {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(i) => Err(error(format!("{what} {i} = {} is not finite", v[i]))),
    }
}
