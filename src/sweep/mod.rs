//! `sweep` (issue 12): decisions on many objects outside the catalog, judged by statics.
//!
//! - [`draw`]: random boxes (or a mass × friction grid) and their object files;
//! - [`statics`]: the ground truth of eqs. (13), (14), (21) and the ±10 % margin band (tool
//!   side: the robot never sees it);
//! - [`run`]: one object's mission in the simulator, in this process;
//! - [`report`]: `sweep.csv` and the summary lines;
//! - [`maps`]: the PNG maps (the paper's Fig. 6 left, measured).

pub mod draw;
pub mod maps;
pub mod report;
pub mod run;
pub mod statics;
