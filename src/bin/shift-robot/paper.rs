//! `shift-robot paper`: the table of docs/model.md section 8 (PR, RN, ND, DS with and without
//! the robot) and the paper's lever-angle figures.

use crate::common::*;
use crate::plot;
use clap::Args;
use shift_robot::model::scenario::{self, Process};
use shift_robot::model::Config;
use shift_robot::physics::{Detent, DEG};
use std::path::PathBuf;
use std::sync::Arc;

// The table of docs/model.md section 8: PR, RN, ND, DS with and without the robot.
#[derive(Args)]
pub struct PaperArgs {
    /// Write the lever-angle figures (the paper's Fig. 8 and 10) as PNG into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

pub fn run(cli: &Global, a: &PaperArgs) -> Result<(), String> {
    paper(cli, &cli.config()?, cli.detent()?, a.plot.as_ref())
}

fn paper(
    cli: &Global,
    base: &Config,
    detent: Arc<Detent>,
    plot: Option<&PathBuf>,
) -> Result<(), String> {
    // each run stands alone: one that fails is its cell's error
    let rows = scenario::paper_cells(base, detent.clone());
    if cli.json {
        print_json(&paper_rows(&rows))?;
    } else {
        print_paper_table(&rows);
    }
    if let Some(dir) = plot {
        let mut series = Vec::new();
        for robot in [true, false] {
            for p in Process::ALL {
                let cfg = Config {
                    phi0: p.phi0(),
                    robot_attached: robot,
                    ..base.clone()
                };
                let mut pts = Vec::new();
                // a run that fails is drawn up to where it left the plate
                let _ = scenario::run_passive(&cfg, detent.clone(), 1.5, 1e-3, |o| {
                    pts.push((o.time, o.phi1 / DEG))
                });
                series.push((robot, p, pts));
            }
        }
        let files = plot::paper_figures(dir, &series, &detent)?;
        for f in files {
            eprintln!("wrote {}", f.display());
        }
    }
    Ok(())
}
