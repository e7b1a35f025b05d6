//! The rig's SSP 1.0 packages: `ShiftRig.ssp` (the test sequence) and `ShiftCharacteristic.ssp`
//! (the force–travel characteristic: the controller's sweep), each with the FMI 2.0 FMUs, and
//! the same two under `3.0/` with the FMI 3.0 ones. Each holds both FMUs under `resources/` (the
//! robot's carrying a shifter's plate where it is not the FMU's own), and
//! a `SystemStructure.ssd` with the robot (component `robot`) and the controller (component
//! `controller`), their connectors and connections, and inline parameter sets, all named
//! [`PARAMETER_SET`] (engines such as Ecos apply sets by name): the start in the notch of the
//! sequence's first gear, the controller's crests from the same plate, for the sequence the
//! limit block at the best position of the limit-block sweep, for the characteristic the sweep
//! to the last gear's notch; each only where it differs from the FMU's default. The system
//! carries OMSimulator's annotation (a fixed-step master) besides the standard content.
//! Connectors come from the models' tables.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use shift_robot::fmu::schema::{format_real, Causality, Kind, VarType, Variable};
use shift_robot::fmu::FmuModel;
use shift_robot::fmus::rig_controller::RigControllerFmu;
use shift_robot::fmus::shift_robot::shifter;
use shift_robot::model::scenario::{best_position, sweep_limit};
use shift_robot::model::{Config, Settings, ShiftRobot};
use shift_robot::physics::{default_resources_dir, load_detent, Detent, DetentParams, DEG};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The name of every component's parameter set.
pub const PARAMETER_SET: &str = "rig";

/// A parameter value of a set.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The value as the SSV writes it, and as the FMU's table writes its start.
    pub fn text(&self) -> String {
        match self {
            Value::Real(x) => format_real(*x),
            Value::Boolean(b) => b.to_string(),
            Value::String(s) => s.clone(),
        }
    }
}

/// `parameters` without those that equal the model's default start value.
fn differing<S: Default, O>(
    table: &'static [Variable<S, O>],
    parameters: Vec<(&'static str, Value)>,
) -> Vec<(&'static str, Value)> {
    parameters
        .into_iter()
        .filter(|(n, v)| {
            let row = table
                .iter()
                .find(|r| r.name == *n)
                .unwrap_or_else(|| panic!("parameter `{n}` is not in the table"));
            row.start_text() != Some(v.text())
        })
        .collect()
}

/// One component of the system.
pub struct Component {
    pub name: &'static str,
    pub fmu: &'static str,
    /// (variable name, causality, type, unit) of each connector.
    pub connectors: Vec<(String, Causality, VarType, Option<String>)>,
    pub parameters: Vec<(&'static str, Value)>,
    /// Files the component's FMU carries in the package beyond the built FMU's: (the name under
    /// the FMU's `resources/`, the file), such as a shifter's plate.
    pub carries: Vec<(String, PathBuf)>,
}

/// Where a shifter's plate goes in the robot's FMU inside a package: `resources/plate/`, apart
/// from the FMU's own files.
const PLATE_DIR: &str = "plate";

/// The robot's `detent_profile` in a package for `shifter`, and the files its FMU must carry for
/// it: the FMU's own plate (the default) as it is, another plate carried in the FMU under
/// [`PLATE_DIR`] by its file name, so that the package runs on any machine, not only beside the
/// file it was built from.
fn carried_plate(shifter: &Settings) -> (String, Vec<(String, PathBuf)>) {
    let own = Settings::default().detent_profile;
    if shifter.detent_profile == own {
        return (own, Vec::new());
    }
    let file = shifter.profile_path(&default_resources_dir());
    let base = file
        .file_name()
        .map_or_else(|| "plate.csv".into(), |n| n.to_string_lossy().into_owned());
    let name = format!("{PLATE_DIR}/{base}");
    (name.clone(), vec![(name, file)])
}

/// The connectors of a model: its inputs and outputs, from its table.
fn connectors_of<S, O>(
    table: &'static [Variable<S, O>],
) -> Vec<(String, Causality, VarType, Option<String>)> {
    table
        .iter()
        .filter(|v| matches!(v.causality, Causality::Input | Causality::Output))
        .map(|v| {
            (
                v.name.to_string(),
                v.causality,
                v.var_type(),
                v.unit.map(String::from),
            )
        })
        .collect()
}

/// The rig's connections: controller outputs to robot inputs and robot outputs (the rig's
/// sensors) to controller inputs, as (start component, connector, end component, connector).
pub const CONNECTIONS: &[(&str, &str, &str, &str)] = &[
    ("controller", "x", "robot", "x"),
    ("controller", "y", "robot", "y"),
    ("controller", "locked", "robot", "locked"),
    ("robot", "phi1", "controller", "phi1"),
    ("robot", "joint_angle", "controller", "joint_angle"),
    ("robot", "robot_torque", "controller", "robot_torque"),
];

/// The block position chosen by the paper's rule on the limit-block sweep in ND (71° to
/// 72.5° in steps of 0.25°), as a joint angle, with its lever angle.
pub fn best_limit_block() -> Result<(f64, f64), String> {
    let det = Arc::new(load_detent(
        &default_resources_dir().join("detent_profile.csv"),
        DetentParams::default(),
    )?);
    let cfg = Config::default();
    let angles: Vec<f64> = (0..7).map(|k| (71.0 + 0.25 * k as f64) * DEG).collect();
    let rows = sweep_limit(&cfg, det, &angles, || {}).map_err(|e| e.to_string())?;
    let best = best_position(&rows).ok_or("the limit-block sweep has no admissible position")?;
    Ok((best.joint_angle_deg * DEG, best.lever_angle_deg * DEG))
}

/// What a rig SSP runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RigTest {
    /// The test sequence: pushes, releases, passive runs (`ShiftRig.ssp`).
    Sequence,
    /// The force–travel characteristic: the controller's sweep from the order's first gear to
    /// its last gear's notch, without the limit block (`ShiftCharacteristic.ssp`).
    Characteristic,
}

impl RigTest {
    pub fn name(self) -> &'static str {
        match self {
            RigTest::Sequence => "ShiftRig",
            RigTest::Characteristic => "ShiftCharacteristic",
        }
    }
}

/// The robot's component (`robot`, ShiftRobot.fmu): its parameter set is `params` and the
/// shifter of `shifter` (its plate and the shifter file's parameters), each only where it
/// differs from the FMU's default.
fn robot_component(shifter: &Settings, mut params: Vec<(&'static str, Value)>) -> Component {
    let robot = <ShiftRobot as FmuModel>::VARIABLES;
    let (profile, carries) = carried_plate(shifter);
    params.push(("detent_profile", Value::String(profile)));
    for name in shifter::KEYS.iter().filter(|k| **k != "profile") {
        if let Some(Kind::RealSetting { get, .. }) =
            robot.iter().find(|v| v.name == *name).map(|v| v.kind)
        {
            params.push((name, Value::Real(get(shifter))));
        }
    }
    Component {
        name: "robot",
        fmu: "resources/ShiftRobot.fmu",
        connectors: connectors_of(robot),
        parameters: differing(robot, params),
        carries,
    }
}

/// The two components of the shift rig with their parameter sets, for the test `test` over `order`
/// (gears, each the next toward S) and the shifter of `shifter` (the robot's FMU settings: the
/// defaults, or a shifter file's or a plate's) with its detent `det` (loaded from the shifter's
/// plate and detent parameters): the robot starts at rest in the notch of the order's first gear,
/// and the controller's crests are the shifter's.
pub fn rig_components(
    order: &str,
    shifter: &Settings,
    det: &Detent,
    test: RigTest,
) -> Result<Vec<Component>, String> {
    if det.gears.len() != 5 {
        return Err("the rig's plate must have the five gears P, R, N, D, S".into());
    }
    let crest_names = ["crest_PR", "crest_RN", "crest_ND", "crest_DS"];
    let mut ctrl_params: Vec<(&'static str, Value)> = crest_names
        .iter()
        .zip(&det.crests)
        .map(|(n, c)| (*n, Value::Real(*c)))
        .collect();
    ctrl_params.push(("H", Value::Real(Config::default().robot.h)));
    ctrl_params.push(("shift_order", Value::String(order.into())));
    let rig = shift_robot::rig::RigParams {
        shift_order: order.into(),
        ..Default::default()
    };
    let shifts = rig.shifts()?;
    let (first, last) = (shifts[0].0, shifts[shifts.len() - 1].1);
    let mut robot_params = vec![("phi0", Value::Real(det.gears[first].notch))];
    match test {
        RigTest::Sequence => {
            let (limit_joint, _) = best_limit_block()?;
            robot_params.push(("limit_block_enabled", Value::Boolean(true)));
            robot_params.push(("limit_block_joint_angle", Value::Real(limit_joint)));
        }
        RigTest::Characteristic => {
            ctrl_params.push(("characteristic", Value::Boolean(true)));
            ctrl_params.push(("characteristic_end", Value::Real(det.gears[last].notch)));
        }
    }
    Ok(vec![
        robot_component(shifter, robot_params),
        Component {
            name: "controller",
            fmu: "resources/RigController.fmu",
            connectors: connectors_of(<RigControllerFmu as FmuModel>::VARIABLES),
            parameters: differing(<RigControllerFmu as FmuModel>::VARIABLES, ctrl_params),
            carries: Vec::new(),
        },
    ])
}

/// `SystemStructure.ssd` for `components`, `connections` and a default experiment to
/// `stop_time` with communication steps of `step` (OMSimulator's annotation).
pub fn system_structure(
    name: &str,
    components: &[Component],
    connections: &[(&str, &str, &str, &str)],
    stop_time: f64,
    step: f64,
) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let ok = |r: std::io::Result<()>| r.expect("writing XML to memory cannot fail");
    ok(w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))));
    let mut root = BytesStart::new("ssd:SystemStructureDescription");
    for (k, v) in [
        (
            "xmlns:ssc",
            "http://ssp-standard.org/SSP1/SystemStructureCommon",
        ),
        (
            "xmlns:ssd",
            "http://ssp-standard.org/SSP1/SystemStructureDescription",
        ),
        (
            "xmlns:ssv",
            "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
        ),
        (
            "xmlns:oms",
            "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
        ),
        ("version", "1.0"),
        ("name", name),
        (
            "generationTool",
            concat!("shift_robot fmu-build ", env!("CARGO_PKG_VERSION")),
        ),
    ] {
        root.push_attribute((k, v));
    }
    ok(w.write_event(Event::Start(root)));
    let mut sys = BytesStart::new("ssd:System");
    sys.push_attribute(("name", name));
    ok(w.write_event(Event::Start(sys)));
    ok(w.write_event(Event::Start(BytesStart::new("ssd:Elements"))));
    for c in components {
        let mut e = BytesStart::new("ssd:Component");
        e.push_attribute(("name", c.name));
        e.push_attribute(("type", "application/x-fmu-sharedlibrary"));
        e.push_attribute(("source", c.fmu));
        ok(w.write_event(Event::Start(e)));
        ok(w.write_event(Event::Start(BytesStart::new("ssd:Connectors"))));
        // every output, and the inputs a connection feeds: an input that nothing feeds keeps
        // its start value. (fmpy 0.3's SSP reader pairs such an input with the source of the
        // connection it looked at before, so listing it would feed it a foreign signal.)
        let fed = |n: &str| {
            connections
                .iter()
                .any(|(_, _, b, bc)| *b == c.name && *bc == n)
        };
        for (n, caus, ty, unit) in c
            .connectors
            .iter()
            .filter(|k| k.1 != Causality::Input || fed(&k.0))
        {
            let mut k = BytesStart::new("ssd:Connector");
            k.push_attribute(("name", n.as_str()));
            k.push_attribute(("kind", caus.as_str()));
            ok(w.write_event(Event::Start(k)));
            let mut t = BytesStart::new(format!("ssc:{}", ty.as_str()));
            if let Some(u) = unit {
                t.push_attribute(("unit", u.as_str()));
            }
            ok(w.write_event(Event::Empty(t)));
            ok(w.write_event(Event::End(BytesEnd::new("ssd:Connector"))));
        }
        ok(w.write_event(Event::End(BytesEnd::new("ssd:Connectors"))));
        if !c.parameters.is_empty() {
            ok(w.write_event(Event::Start(BytesStart::new("ssd:ParameterBindings"))));
            ok(w.write_event(Event::Start(BytesStart::new("ssd:ParameterBinding"))));
            ok(w.write_event(Event::Start(BytesStart::new("ssd:ParameterValues"))));
            let mut ps = BytesStart::new("ssv:ParameterSet");
            ps.push_attribute(("version", "1.0"));
            ps.push_attribute(("name", PARAMETER_SET));
            ok(w.write_event(Event::Start(ps)));
            ok(w.write_event(Event::Start(BytesStart::new("ssv:Parameters"))));
            for (n, v) in &c.parameters {
                let mut p = BytesStart::new("ssv:Parameter");
                p.push_attribute(("name", *n));
                ok(w.write_event(Event::Start(p)));
                let tag = match v {
                    Value::Real(_) => "ssv:Real",
                    Value::Boolean(_) => "ssv:Boolean",
                    Value::String(_) => "ssv:String",
                };
                let mut e = BytesStart::new(tag);
                e.push_attribute(("value", v.text().as_str()));
                ok(w.write_event(Event::Empty(e)));
                ok(w.write_event(Event::End(BytesEnd::new("ssv:Parameter"))));
            }
            ok(w.write_event(Event::End(BytesEnd::new("ssv:Parameters"))));
            ok(w.write_event(Event::End(BytesEnd::new("ssv:ParameterSet"))));
            ok(w.write_event(Event::End(BytesEnd::new("ssd:ParameterValues"))));
            ok(w.write_event(Event::End(BytesEnd::new("ssd:ParameterBinding"))));
            ok(w.write_event(Event::End(BytesEnd::new("ssd:ParameterBindings"))));
        }
        ok(w.write_event(Event::End(BytesEnd::new("ssd:Component"))));
    }
    ok(w.write_event(Event::End(BytesEnd::new("ssd:Elements"))));
    ok(w.write_event(Event::Start(BytesStart::new("ssd:Connections"))));
    for (a, ac, b, bc) in connections {
        let mut e = BytesStart::new("ssd:Connection");
        e.push_attribute(("startElement", *a));
        e.push_attribute(("startConnector", *ac));
        e.push_attribute(("endElement", *b));
        e.push_attribute(("endConnector", *bc));
        ok(w.write_event(Event::Empty(e)));
    }
    ok(w.write_event(Event::End(BytesEnd::new("ssd:Connections"))));
    // OMSimulator's system type: a weakly coupled system under its fixed-step master
    ok(w.write_event(Event::Start(BytesStart::new("ssd:Annotations"))));
    let mut a = BytesStart::new("ssc:Annotation");
    a.push_attribute(("type", "org.openmodelica"));
    ok(w.write_event(Event::Start(a)));
    ok(w.write_event(Event::Start(BytesStart::new("oms:Annotations"))));
    ok(w.write_event(Event::Start(BytesStart::new("oms:SimulationInformation"))));
    let mut m = BytesStart::new("oms:FixedStepMaster");
    m.push_attribute(("description", "oms-ma"));
    m.push_attribute(("stepSize", format_real(step).as_str()));
    ok(w.write_event(Event::Empty(m)));
    ok(w.write_event(Event::End(BytesEnd::new("oms:SimulationInformation"))));
    ok(w.write_event(Event::End(BytesEnd::new("oms:Annotations"))));
    ok(w.write_event(Event::End(BytesEnd::new("ssc:Annotation"))));
    ok(w.write_event(Event::End(BytesEnd::new("ssd:Annotations"))));
    ok(w.write_event(Event::End(BytesEnd::new("ssd:System"))));
    let mut de = BytesStart::new("ssd:DefaultExperiment");
    de.push_attribute(("startTime", "0"));
    de.push_attribute(("stopTime", format_real(stop_time).as_str()));
    ok(w.write_event(Event::Empty(de)));
    ok(w.write_event(Event::End(BytesEnd::new("ssd:SystemStructureDescription"))));
    let mut s = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    s.push('\n');
    s
}

/// An SSP made from the options, before the FMUs it holds are built: where it goes, its
/// `SystemStructure.ssd`, and its FMUs. Planning every SSP first refuses a bad option before
/// anything is built or written.
#[derive(Clone, Debug)]
pub struct Ssp {
    /// The `.ssp` file it is written to.
    pub path: PathBuf,
    ssd: String,
    fmus: Vec<Packed>,
}

/// An FMU of a package: its name in the archive, the built FMU, and the files it carries there
/// besides (see [`Component::carries`]).
#[derive(Clone, Debug)]
struct Packed {
    name: &'static str,
    fmu: PathBuf,
    carries: Vec<(String, PathBuf)>,
}

impl Packed {
    fn of(c: &Component, fmu: PathBuf) -> Packed {
        Packed {
            name: c.fmu,
            fmu,
            carries: c.carries.clone(),
        }
    }

    /// The FMU as the package holds it: the built one, with the carried files added under its
    /// `resources/` (its entries copied as they are).
    fn bytes(&self) -> Result<Vec<u8>, String> {
        let built = crate::read(&self.fmu)?;
        if self.carries.is_empty() {
            return Ok(built);
        }
        let at = |e: zip::result::ZipError| format!("{}: {e}", self.fmu.display());
        let mut archive = zip::ZipArchive::new(std::io::Cursor::new(built)).map_err(at)?;
        let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        for k in 0..archive.len() {
            zip.raw_copy_file(archive.by_index_raw(k).map_err(at)?)
                .map_err(at)?;
        }
        for (name, file) in &self.carries {
            crate::add_file(&mut zip, &format!("resources/{name}"), &crate::read(file)?)?;
        }
        Ok(zip.finish().map_err(at)?.into_inner())
    }
}

impl Ssp {
    /// Write the package, reading its FMUs, which must exist by now.
    pub fn write(&self) -> Result<&Path, String> {
        let out = &self.path;
        let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
        let mut zip = zip::ZipWriter::new(file);
        crate::add_file(&mut zip, "SystemStructure.ssd", self.ssd.as_bytes())?;
        for fmu in &self.fmus {
            crate::add_file(&mut zip, fmu.name, &fmu.bytes()?)?;
        }
        zip.finish().map_err(|e| format!("zip: {e}"))?;
        Ok(out)
    }

    /// The same system beside the FMUs of `dir` (the FMI 3.0 pair's directory: the rig's
    /// systems are the same for both pairs): the package and the FMUs it holds from its own
    /// directory move there.
    pub fn in_dir(&self, dir: &Path) -> Ssp {
        let from = self.path.parent().expect("an SSP file has a directory");
        let moved = |p: &Path| {
            p.strip_prefix(from)
                .map_or_else(|_| p.to_path_buf(), |rel| dir.join(rel))
        };
        Ssp {
            path: moved(&self.path),
            ssd: self.ssd.clone(),
            fmus: self
                .fmus
                .iter()
                .map(|f| Packed {
                    fmu: moved(&f.fmu),
                    ..f.clone()
                })
                .collect(),
        }
    }
}

/// `<fmu_dir>/ShiftRig.ssp` or `ShiftCharacteristic.ssp` for the test `test` over `order` and the
/// robot's shifter `shifter` with its detent `det` (see [`rig_components`]), to hold the FMUs in
/// `fmu_dir` (the FMI 2.0 or the FMI 3.0 pair). The characteristic's stop time covers its sweep
/// (the dwell, the sweep at the default rate, a second to spare).
pub fn rig(
    fmu_dir: &Path,
    order: &str,
    shifter: &Settings,
    det: &Detent,
    test: RigTest,
) -> Result<Ssp, String> {
    let components = rig_components(order, shifter, det, test)?;
    let experiment = <RigControllerFmu as FmuModel>::EXPERIMENT;
    let stop_time = match test {
        RigTest::Sequence => experiment.stop_time,
        RigTest::Characteristic => {
            let rig = shift_robot::rig::RigParams {
                shift_order: order.into(),
                ..Default::default()
            };
            let shifts = rig.shifts()?;
            let span = det.gears[shifts[0].0].notch - det.gears[shifts[shifts.len() - 1].1].notch;
            (rig.dwell + span / rig.characteristic_rate + 1.0).ceil()
        }
    };
    let ssd = system_structure(
        test.name(),
        &components,
        CONNECTIONS,
        stop_time,
        experiment.step,
    );
    Ok(Ssp {
        path: fmu_dir.join(format!("{}.ssp", test.name())),
        ssd,
        fmus: components
            .iter()
            .map(|c| Packed::of(c, fmu_dir.join(c.fmu.trim_start_matches("resources/"))))
            .collect(),
    })
}

/// The vehicle system's name, and its SSP's.
pub const VEHICLE_SYSTEM: &str = "ShiftInVehicle";

/// The Real outputs of an FMI 2.0 Co-Simulation FMU, read from its `modelDescription.xml`.
pub fn fmi2_real_outputs(fmu: &Path) -> Result<Vec<String>, String> {
    use quick_xml::events::Event as E;
    let name = fmu.display().to_string();
    let file = std::fs::File::open(fmu).map_err(|e| format!("{name}: {e}"))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{name}: not an FMU: {e}"))?;
    let mut xml = String::new();
    std::io::Read::read_to_string(
        &mut zip
            .by_name("modelDescription.xml")
            .map_err(|e| format!("{name}: no modelDescription.xml: {e}"))?,
        &mut xml,
    )
    .map_err(|e| format!("{name}: modelDescription.xml: {e}"))?;
    let mut reader = quick_xml::Reader::from_str(&xml);
    let attr = |e: &BytesStart, key: &[u8]| {
        e.attributes()
            .flatten()
            .find(|a| a.key.as_ref() == key)
            .map(|a| String::from_utf8_lossy(&a.value).into_owned())
    };
    let (mut outputs, mut current, mut version, mut cs) = (Vec::new(), None, None, false);
    loop {
        match reader.read_event() {
            Ok(E::Start(e)) | Ok(E::Empty(e)) => match e.name().as_ref() {
                b"fmiModelDescription" => version = attr(&e, b"fmiVersion"),
                b"CoSimulation" => cs = true,
                b"ScalarVariable" => {
                    current = (attr(&e, b"causality").as_deref() == Some("output"))
                        .then(|| attr(&e, b"name"))
                        .flatten()
                }
                b"Real" => {
                    if let Some(n) = current.take() {
                        outputs.push(n);
                    }
                }
                _ => {}
            },
            Ok(E::End(e)) if e.name().as_ref() == b"ScalarVariable" => current = None,
            Ok(E::Eof) => break,
            Err(e) => return Err(format!("{name}: modelDescription.xml: {e}")),
            _ => {}
        }
    }
    if version.as_deref() != Some("2.0") || !cs {
        return Err(format!(
            "{name}: the vehicle must be an FMI 2.0 Co-Simulation FMU (libcosim's SSP loads those), this one is fmiVersion {}{}",
            version.unwrap_or_else(|| "?".into()),
            if cs { "" } else { " without Co-Simulation" }
        ));
    }
    Ok(outputs)
}

/// `ShiftInVehicle.ssp` for `fmu_dir` (beside the FMI 2.0 ShiftRobot.fmu): the shifter of `shifter`
/// with its detent `det` (component `robot`, the lever alone at rest in the notch of `gear`, as in
/// a car) on the vehicle FMU `vehicle` from any exporter (component `vehicle`), whose Real outputs
/// `ax` and `ay` (m/s² at the shifter's mount, along the lever plane's X and Y) feed the robot's
/// `base_ax` and `base_ay`. The default experiment runs to `stop_time`.
pub fn vehicle(
    fmu_dir: &Path,
    vehicle: &Path,
    (ax, ay): (&str, &str),
    shifter: &Settings,
    det: &Detent,
    gear: &str,
    stop_time: f64,
) -> Result<Ssp, String> {
    if !(stop_time.is_finite() && stop_time > 0.0) {
        return Err(format!(
            "--vehicle-stop-time {stop_time} must be a positive time (s)"
        ));
    }
    let outputs = fmi2_real_outputs(vehicle)?;
    for n in [ax, ay] {
        if !outputs.iter().any(|o| o == n) {
            return Err(format!(
                "{}: the vehicle FMU has no Real output `{n}` to feed the shifter's base acceleration (its Real outputs: {})",
                vehicle.display(),
                outputs.join(", ")
            ));
        }
    }
    let g = det.gears.iter().find(|g| g.name == gear).ok_or_else(|| {
        let names: Vec<&str> = det.gears.iter().map(|g| g.name.as_str()).collect();
        format!(
            "gear `{gear}` is not one of the plate's gears ({})",
            names.join(", ")
        )
    })?;
    let components = vec![
        robot_component(
            shifter,
            vec![
                ("phi0", Value::Real(g.notch)),
                ("robot_attached", Value::Boolean(false)),
            ],
        ),
        Component {
            name: "vehicle",
            fmu: "resources/Vehicle.fmu",
            connectors: outputs
                .iter()
                .map(|n| (n.clone(), Causality::Output, VarType::Real, None))
                .collect(),
            parameters: Vec::new(),
            carries: Vec::new(),
        },
    ];
    let connections = [
        ("vehicle", ax, "robot", "base_ax"),
        ("vehicle", ay, "robot", "base_ay"),
    ];
    let step = <ShiftRobot as FmuModel>::EXPERIMENT.step;
    let ssd = system_structure(VEHICLE_SYSTEM, &components, &connections, stop_time, step);
    Ok(Ssp {
        path: fmu_dir.join(format!("{VEHICLE_SYSTEM}.ssp")),
        ssd,
        fmus: vec![
            Packed::of(&components[0], fmu_dir.join("ShiftRobot.fmu")),
            Packed::of(&components[1], vehicle.to_path_buf()),
        ],
    })
}
