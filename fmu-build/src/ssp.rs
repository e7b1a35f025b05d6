//! The rig SSP.
