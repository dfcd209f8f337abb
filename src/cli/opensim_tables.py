"""kneesim's OpenSim step: the tables `kneesim import` reads, written by OpenSim.

From a model (.osim), an Inverse Kinematics motion (.mot) and the ExternalLoads (.xml) of one
trial, OpenSim's own tools write, into one folder:

- id.sto      Inverse Dynamics over the whole motion, on a copy of the model without any force
              (no muscles, no actuators, no passive forces): the generalised forces that the
              motion and the ground reaction need, each coordinate's whole load.
- jr.sto      a JointReaction analysis of the knee, on the child (the tibia), in the child's
              frame, on that force-free copy actuated by one coordinate actuator per Inverse
              Dynamics column replaying it (`forces_file`): the whole load on the tibia of
              everything that crosses the knee, its moment about the point the `_px`, `_py`,
              `_pz` columns name (the knee joint's frame on the tibia).
- knee.sto, ankle.sto, heel.sto
              PointKinematics positions in the ground frame (OpenSim labels their columns
              state_0, state_1, state_2): the knee joint centre K (the tibia's origin), the ankle
              joint centre (the ankle joint's frame on the tibia) and the heel (the calcaneus'
              origin), which a knee with a gastrocnemius needs.
- balance.sto an independent Newton-Euler balance of the shank and foot (every body below the
              knee), from the model's mass properties, the same filtered kinematics and the
              ground reaction: the force on the tibia across the knee and its moment about K,
              in the tibia's frame. It is a check of jr.sto, computed without OpenSim's
              dynamics (finite differences of the bodies' poses).
- tables.json what was written, for `kneesim opensim` to name the import command.

`kneesim opensim` runs this script with the Python that has OpenSim 4 (`pip install opensim`
or `conda install -c opensim-org opensim`); `kneesim opensim --script` prints it.
"""

import argparse
import json
import math
import os
import shutil
import sys
import tempfile
from xml.sax.saxutils import escape

# Exit statuses, read by `kneesim opensim`.
BAD_INPUT = 2
NO_OPENSIM = 3
OPENSIM_FAILED = 4


class InputProblem(Exception):
    """A model, motion or loads file that cannot be used: said in one line."""


def fail(status, message):
    say(message)
    sys.exit(status)


# Where this script's own messages go: standard error, kept aside while OpenSim's messages
# are sent to opensim.log.
MESSAGES = sys.stderr


def say(message):
    print(f"kneesim opensim: {message}", file=MESSAGES, flush=True)


class OpenSimLog:
    """Standard output and error, at the level of the process (OpenSim's C++ writes there),
    sent to a log file while OpenSim runs."""

    def __init__(self, path):
        self.path = path

    def __enter__(self):
        global MESSAGES
        sys.stdout.flush()
        sys.stderr.flush()
        self.saved = (os.dup(1), os.dup(2))
        self.log = open(self.path, "w", encoding="utf-8")
        MESSAGES = os.fdopen(os.dup(self.saved[1]), "w")
        os.dup2(self.log.fileno(), 1)
        os.dup2(self.log.fileno(), 2)
        return self

    def __exit__(self, *_):
        global MESSAGES
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(self.saved[0], 1)
        os.dup2(self.saved[1], 2)
        for fd in self.saved:
            os.close(fd)
        self.log.close()
        MESSAGES.close()
        MESSAGES = sys.stderr


def parse_arguments(argv):
    p = argparse.ArgumentParser(
        prog="kneesim opensim",
        description="Write the tables kneesim import reads, with OpenSim's own tools.",
    )
    p.add_argument("--model", required=True, help="the subject's model (.osim)")
    p.add_argument("--ik", required=True, help="the trial's Inverse Kinematics motion (.mot)")
    p.add_argument(
        "--external-loads", required=True, help="the trial's ExternalLoads file (.xml)"
    )
    p.add_argument("--out", required=True, help="the folder the tables are written to")
    p.add_argument("--side", choices=["r", "l"], default="r", help="the leg (default r)")
    p.add_argument("--start", type=float, help="first time (s; default the motion's first)")
    p.add_argument("--end", type=float, help="last time (s; default the motion's last)")
    p.add_argument(
        "--lowpass-hz",
        type=float,
        default=6.0,
        help="low-pass cut-off for the coordinates, as OpenSim's tools take it (default 6)",
    )
    return p.parse_args(argv)


def main(argv):
    args = parse_arguments(argv)
    try:
        import opensim as osim  # noqa: F401
    except ImportError as e:
        fail(
            NO_OPENSIM,
            f"this Python ({sys.executable}) cannot import opensim ({e}): install OpenSim 4's "
            "Python package (pip install opensim, or conda install -c opensim-org opensim), "
            "or run this with a Python that has it (kneesim opensim --python PYTHON)",
        )
    # OpenSim's logger writes opensim.log in the working folder at its first message: its
    # messages go to the output folder's opensim.log instead (OpenSimLog below).
    osim.Logger.removeFileSink()
    for flag, path in (("--model", args.model), ("--ik", args.ik),
                       ("--external-loads", args.external_loads)):
        if not os.path.isfile(path):
            fail(BAD_INPUT, f"{flag} {path}: no such file")
    if os.path.exists(args.out) and not os.path.isdir(args.out):
        fail(BAD_INPUT, f"--out {args.out}: not a folder")
    os.makedirs(args.out, exist_ok=True)
    log = os.path.join(args.out, "opensim.log")
    try:
        with OpenSimLog(log):
            written = run(osim, args)
    except InputProblem as e:
        fail(BAD_INPUT, str(e))
    except RuntimeError as e:
        fail(OPENSIM_FAILED, f"OpenSim failed: {e} (OpenSim's messages are in {log})")
    print(json.dumps(written))


def run(osim, args):
    osim.Logger.setLevelString("info")
    model_path = os.path.abspath(args.model)
    ik_path = os.path.abspath(args.ik)
    model = readable("--model", args.model, lambda: osim.Model(model_path))
    model.initSystem()
    side = args.side
    tibia = body_named(model, f"tibia_{side}")
    knee = joint_with_child(model, tibia.getName())
    ankle = joint_with_parent(model, tibia.getName())
    calcn = body_named(model, f"calcn_{side}")
    below = bodies_below(model, tibia.getName())

    work = tempfile.mkdtemp(prefix="kneesim-opensim-")
    try:
        loads_xml, grf_file, vertical, external = external_loads(
            osim, os.path.abspath(args.external_loads), work, set(below)
        )
        motion = readable("--ik", args.ik, lambda: osim.Storage(ik_path))
        grf = readable("--external-loads", f"{args.external_loads}'s data file {grf_file}",
                       lambda: osim.Storage(grf_file))
        # Where both the motion and the ground reaction have data: beyond the ground
        # reaction's end, OpenSim would extrapolate it.
        first = max(motion.getFirstTime(), grf.getFirstTime())
        last = min(motion.getLastTime(), grf.getLastTime())
        start = first if args.start is None else args.start
        end = last if args.end is None else args.end
        if not first - 1e-9 <= start < end <= last + 1e-9:
            raise InputProblem(
                f"--start {start:g} --end {end:g}: the motion {args.ik} runs from "
                f"{motion.getFirstTime():g} s to {motion.getLastTime():g} s and its ground "
                f"reaction {grf_file} from {grf.getFirstTime():g} s to {grf.getLastTime():g} s"
            )
        if args.end is None and last < motion.getLastTime():
            say(f"the ground reaction forces end at {last:g} s, before the motion "
                f"({motion.getLastTime():g} s): the tables end there")
        say(f"Inverse Dynamics from {start:g} s to {end:g} s, on {model.getName()} without forces")
        bare_path = os.path.join(work, "force-free.osim")
        bare = force_free(osim, model_path)
        bare.printToXML(bare_path)

        id_path = os.path.join(work, "id.sto")
        inverse_dynamics(osim, bare_path, ik_path, loads_xml, start, end, args.lowpass_hz,
                         work, "id.sto")
        say(f"JointReaction of {knee.getName()} on {tibia.getName()} in {tibia.getName()}, "
            "replaying the Inverse Dynamics forces, and PointKinematics of knee, ankle, heel")
        replay_path = os.path.join(work, "replay.osim")
        replaying(osim, bare_path, id_path).printToXML(replay_path)
        analyses(osim, replay_path, ik_path, loads_xml, id_path, start, end, args.lowpass_hz,
                 work, knee, tibia.getName(), ankle, calcn.getName())

        say("the Newton-Euler balance of " + ", ".join(below))
        jr_times = [row[0] for row in
                    read_sto(os.path.join(work, "kneesim_JointReaction_ReactionLoads.sto"))[1]]
        balance_rows = balance(osim, model_path, ik_path, grf_file, external, below,
                               tibia.getName(), jr_times, args.lowpass_hz)

        outputs = {
            "id": ("id.sto", id_path),
            "jr": ("jr.sto", os.path.join(work, "kneesim_JointReaction_ReactionLoads.sto")),
            "knee": ("knee.sto", os.path.join(work, "kneesim_knee_knee_pos.sto")),
            "ankle": ("ankle.sto", os.path.join(work, "kneesim_ankle_ankle_pos.sto")),
            "heel": ("heel.sto", os.path.join(work, "kneesim_heel_heel_pos.sto")),
        }
        written = {}
        for name, (file, source) in outputs.items():
            if not os.path.isfile(source):
                raise RuntimeError(f"OpenSim wrote no {os.path.basename(source)}")
            target = os.path.join(args.out, file)
            shutil.copyfile(source, target + ".part")
            os.replace(target + ".part", target)
            written[name] = target
        target = os.path.join(args.out, "balance.sto")
        write_balance(target + ".part", balance_rows, tibia.getName(), below)
        os.replace(target + ".part", target)
        written["balance"] = target
    finally:
        shutil.rmtree(work, ignore_errors=True)

    summary = {
        "opensim": osim.GetVersion() if hasattr(osim, "GetVersion") else osim.__version__,
        "model": model_path,
        "model_name": model.getName(),
        "mass_kg": total_mass(model),
        "knee_joint": knee.getName(),
        "tibia": tibia.getName(),
        "ik": ik_path,
        "external_loads": os.path.abspath(args.external_loads),
        "grf": grf_file,
        "contact_column": vertical,
        "grf_labels": [str(grf.getColumnLabels().get(i))
                       for i in range(grf.getColumnLabels().getSize())],
        "start_s": start,
        "end_s": end,
        "tables": written,
        "jr_against_balance": agreement(written["jr"], written["balance"],
                                        f"{knee.getName()}_on_{tibia.getName()}_in_{tibia.getName()}_"),
    }
    target = os.path.join(args.out, "tables.json")
    with open(target + ".part", "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    os.replace(target + ".part", target)
    return summary


def readable(flag, path, read):
    """What `read` makes of an input file, or an input problem naming its flag and file with
    the first line of OpenSim's complaint."""
    try:
        return read()
    except RuntimeError as e:
        reason = str(e).strip().split("\n")[0]
        raise InputProblem(f"{flag} {path}: OpenSim cannot read it ({reason})") from None


def read_sto(path):
    """An OpenSim table's labels and rows, as numbers."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    end = next(i for i, line in enumerate(lines) if line.strip() == "endheader")
    labels = [c.strip() for c in lines[end + 1].split("\t")]
    rows = [[float(c) for c in line.split()] for line in lines[end + 2:] if line.strip()]
    return labels, rows


def agreement(jr_path, balance_path, prefix):
    """How far the JointReaction's load, its moment moved to K, is from the balance's: RMS
    and largest differences of the sagittal force (N) and moment (N*m)."""
    jl, jr = read_sto(jr_path)
    bl, bal = read_sto(balance_path)
    j = {c: i for i, c in enumerate(jl)}
    b = {c: i for i, c in enumerate(bl)}
    force, moment = [], []
    if len(jr) != len(bal) or any(abs(r[0] - q[0]) > 1e-9 for r, q in zip(jr, bal)):
        raise RuntimeError("the balance is not at the JointReaction table's times")
    for r, q in zip(jr, bal):
        fx, fy = r[j[prefix + "fx"]], r[j[prefix + "fy"]]
        m = r[j[prefix + "mz"]] + r[j[prefix + "px"]] * fy - r[j[prefix + "py"]] * fx
        force.append(math.hypot(fx - q[b["fx"]], fy - q[b["fy"]]))
        moment.append(abs(m - q[b["mz"]]))

    def rms(v):
        return math.sqrt(sum(x * x for x in v) / len(v))

    return {"force_rms_n": rms(force), "force_max_n": max(force),
            "moment_rms_nm": rms(moment), "moment_max_nm": max(moment), "rows": len(force)}


def body_named(model, name):
    if not model.getBodySet().contains(name):
        names = ", ".join(b.getName() for b in model.getBodySet())
        raise InputProblem(f"the model has no body {name} (its bodies: {names})")
    return model.getBodySet().get(name)


def joint_with_child(model, body):
    for j in model.getJointSet():
        if j.getChildFrame().findBaseFrame().getName() == body:
            return j
    raise InputProblem(f"no joint of the model has {body} as its child")


def joint_with_parent(model, body):
    found = [j for j in model.getJointSet() if j.getParentFrame().findBaseFrame().getName() == body]
    if len(found) != 1:
        raise InputProblem(
            f"expected one joint below {body} (the ankle), found {len(found)}: "
            + ", ".join(j.getName() for j in found)
        )
    return found[0]


def bodies_below(model, top):
    """The body `top` and every body whose chain of joints reaches it: the shank and foot."""
    parent = {}
    for j in model.getJointSet():
        parent[j.getChildFrame().findBaseFrame().getName()] = (
            j.getParentFrame().findBaseFrame().getName()
        )
    below = []
    for b in model.getBodySet():
        name = b.getName()
        at = name
        while at in parent and at != top:
            at = parent[at]
        if at == top:
            below.append(name)
    return below


def total_mass(model):
    return sum(b.getMass() for b in model.getBodySet())


def external_loads(osim, xml, work, system):
    """A copy of the ExternalLoads whose data file is absolute, the data file, the vertical
    force column of the loads on the shank and foot, and those loads' column names."""
    loads = readable("--external-loads", xml, lambda: osim.ExternalLoads(xml, True))
    data = loads.getDataFileName()
    if not os.path.isabs(data):
        data = os.path.join(os.path.dirname(xml), data)
    data = os.path.normpath(data)
    if not os.path.isfile(data):
        raise InputProblem(f"{xml}: its data file {loads.getDataFileName()} is not at {data}")
    loads.setDataFileName(data)
    on_leg = []
    for i in range(loads.getSize()):
        force = loads.get(i)
        if force.get_applied_to_body() in system:
            for what in ("force_expressed_in_body", "point_expressed_in_body"):
                if force.getPropertyByName(what).toString() != "ground":
                    raise InputProblem(
                        f"{xml}: {force.getName()} is expressed in "
                        f"{force.getPropertyByName(what).toString()}; the balance of the shank "
                        "and foot reads forces and points in ground"
                    )
            on_leg.append((
                force.get_force_identifier(),
                force.get_point_identifier(),
                force.get_torque_identifier(),
            ))
    if not on_leg:
        raise InputProblem(f"{xml}: no external force is applied to {', '.join(sorted(system))}")
    path = os.path.join(work, "external-loads.xml")
    loads.printToXML(path)
    return path, data, on_leg[0][0] + "y", on_leg


def force_free(osim, model_path):
    """The model without any force: muscles, actuators and passive elements removed, so that
    Inverse Dynamics gives each coordinate's whole load and the knee's reaction is the whole
    load across it."""
    model = osim.Model(model_path)
    model.updForceSet().clearAndDestroy()
    model.finalizeConnections()
    return model


def inverse_dynamics(osim, model_path, ik, loads_xml, start, end, lowpass, work, name):
    tool = osim.InverseDynamicsTool()
    model = osim.Model(model_path)  # kept alive while the tool runs
    model.initSystem()
    tool.setModel(model)
    tool.setCoordinatesFileName(ik)
    tool.setExternalLoadsFileName(loads_xml)
    tool.setLowpassCutoffFrequency(lowpass)
    tool.setStartTime(start)
    tool.setEndTime(end)
    tool.setResultsDir(work)
    tool.setOutputGenForceFileName(name)
    tool.setExcludedForces(osim.ArrayStr())
    if not tool.run():
        raise RuntimeError("Inverse Dynamics did not run")


def replaying(osim, model_path, id_path):
    """The force-free model with one coordinate actuator per Inverse Dynamics column, named
    as the column, so that a JointReaction `forces_file` replays the generalised forces."""
    model = osim.Model(model_path)
    forces = osim.Storage(id_path)  # kept alive while its labels are read
    labels = forces.getColumnLabels()
    coordinates = model.getCoordinateSet()
    for i in range(1, labels.getSize()):
        label = str(labels.get(i))
        for suffix in ("_moment", "_force"):
            if label.endswith(suffix) and coordinates.contains(label[: -len(suffix)]):
                actuator = osim.CoordinateActuator(label[: -len(suffix)])
                actuator.setName(label)
                actuator.setOptimalForce(1.0)
                actuator.setMinControl(-math.inf)
                actuator.setMaxControl(math.inf)
                model.addForce(actuator)
                break
        else:
            raise RuntimeError(f"Inverse Dynamics column {label} names no coordinate")
    model.finalizeConnections()
    return model


def analyses(osim, model_path, ik, loads_xml, id_path, start, end, lowpass, work, knee, tibia,
             ankle, calcn):
    """JointReaction of the knee and PointKinematics of K, the ankle and the heel, in one
    AnalyzeTool run over the motion."""
    ankle_in_tibia = osim.PhysicalOffsetFrame.safeDownCast(ankle.getParentFrame())
    ankle_point = (
        ankle_in_tibia.get_translation() if ankle_in_tibia is not None else osim.Vec3(0, 0, 0)
    )
    points = [("knee", tibia, osim.Vec3(0, 0, 0)), ("ankle", tibia, ankle_point),
              ("heel", calcn, osim.Vec3(0, 0, 0))]
    point_xml = "".join(
        f"""
      <PointKinematics name="{name}">
        <on>true</on><start_time>{start!r}</start_time><end_time>{end!r}</end_time>
        <step_interval>1</step_interval><in_degrees>true</in_degrees>
        <body_name>{body}</body_name><point_name>{name}</point_name>
        <point>{p[0]!r} {p[1]!r} {p[2]!r}</point>
        <relative_to_body_name>ground</relative_to_body_name>
      </PointKinematics>"""
        for name, body, p in points
    )
    setup = f"""<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <AnalyzeTool name="kneesim">
    <model_file>{escape(model_path)}</model_file>
    <replace_force_set>false</replace_force_set>
    <results_directory>{escape(work)}</results_directory>
    <output_precision>12</output_precision>
    <initial_time>{start!r}</initial_time>
    <final_time>{end!r}</final_time>
    <solve_for_equilibrium_for_auxiliary_states>false</solve_for_equilibrium_for_auxiliary_states>
    <AnalysisSet name="Analyses">
      <objects>
      <JointReaction name="JointReaction">
        <on>true</on><start_time>{start!r}</start_time><end_time>{end!r}</end_time>
        <step_interval>1</step_interval><in_degrees>true</in_degrees>
        <forces_file>{escape(id_path)}</forces_file>
        <joint_names>{knee.getName()}</joint_names>
        <apply_on_bodies>child</apply_on_bodies>
        <express_in_frame>child</express_in_frame>
      </JointReaction>{point_xml}
      </objects>
    </AnalysisSet>
    <external_loads_file>{escape(loads_xml)}</external_loads_file>
    <coordinates_file>{escape(ik)}</coordinates_file>
    <lowpass_cutoff_frequency_for_coordinates>{lowpass!r}</lowpass_cutoff_frequency_for_coordinates>
  </AnalyzeTool>
</OpenSimDocument>
"""
    path = os.path.join(work, "analyze.xml")
    with open(path, "w", encoding="utf-8") as f:
        f.write(setup)
    if not osim.AnalyzeTool(path).run():
        raise RuntimeError("the JointReaction and PointKinematics analyses did not run")


def balance(osim, model_path, ik, grf_file, external, below, tibia, times, lowpass):
    """The load across the knee on the tibia, from the shank and foot's Newton-Euler balance:
    F = sum m (a - g) - sum F_ext, M_K = sum [(c - K) x m (a - g) + dH/dt]
    - sum [(p - K) x F_ext + T_ext], in the tibia's frame (K: the tibia's origin), at the
    given times (the JointReaction table's, so that the two compare row by row)."""
    model = osim.Model(model_path)
    state = model.initSystem()
    motion = osim.Storage(ik)
    # As OpenSim's Inverse Dynamics tool reads the motion: padded, low-pass filtered,
    # in radians, splined (degree 5).
    if lowpass >= 0:
        motion.pad(motion.getSize() // 2)
        motion.lowpassIIR(lowpass)
    if motion.isInDegrees():
        model.getSimbodyEngine().convertDegreesToRadians(motion)
    splines = osim.GCVSplineSet(5, motion)
    labels = motion.getColumnLabels()
    coordinates = model.getCoordinateSet()
    slots = []
    for i in range(1, labels.getSize()):
        name = str(labels.get(i))
        if coordinates.contains(name):
            slots.append((coordinates.get(name), splines.get(name)))
    grf = GroundReaction(osim, grf_file, external)
    gravity = model.getGravity()
    g = [gravity.get(i) for i in range(3)]
    bodies = [model.getBodySet().get(name) for name in below]
    props = []
    for b in bodies:
        inertia = b.get_inertia()
        i6 = [inertia.get(k) for k in range(6)]
        matrix = [[i6[0], i6[3], i6[4]], [i6[3], i6[1], i6[5]], [i6[4], i6[5], i6[2]]]
        com = b.getMassCenter()
        props.append((b, b.getMass(), com, matrix))
    shank = model.getBodySet().get(tibia)

    def poses(t):
        for coordinate, spline in slots:
            coordinate.setValue(state, spline.calcValue(osim.Vector(1, t)), False)
        model.realizePosition(state)
        out = []
        for b, _, com, _ in props:
            c = vec(b.findStationLocationInGround(state, com))
            rot = [vec(b.expressVectorInGround(state, osim.Vec3(*axis)))
                   for axis in ((1, 0, 0), (0, 1, 0), (0, 0, 1))]
            out.append((c, rot))
        k = vec(shank.getPositionInGround(state))
        axes = [vec(shank.expressVectorInGround(state, osim.Vec3(*axis)))
                for axis in ((1, 0, 0), (0, 1, 0), (0, 0, 1))]
        return out, k, axes

    h = 1e-3
    rows = []
    for t in times:
        at = {k: poses(t + k * h) for k in (-2, -1, 0, 1, 2)}
        bodies_now, knee, tibia_axes = at[0]
        force = [0.0, 0.0, 0.0]
        moment = [0.0, 0.0, 0.0]
        for n, (_, mass, _, inertia) in enumerate(props):
            c = [at[k][0][n][0] for k in (-1, 0, 1)]
            accel = [(c[2][i] - 2 * c[1][i] + c[0][i]) / h**2 for i in range(3)]
            net = [mass * (accel[i] - g[i]) for i in range(3)]
            force = add(force, net)
            moment = add(moment, cross(sub(c[1], knee), net))
            momentum = []
            for k in (-1, 1):
                rot = at[k][0][n][1]
                omega = angular_velocity(at[k - 1][0][n][1], at[k + 1][0][n][1], rot, h)
                momentum.append(spatial_momentum(rot, inertia, omega))
            moment = add(moment, [(momentum[1][i] - momentum[0][i]) / (2 * h) for i in range(3)])
        for f, p, torque in grf.at(t):
            force = sub(force, f)
            moment = sub(moment, add(cross(sub(p, knee), f), torque))
        rows.append((t, in_frame(tibia_axes, force), in_frame(tibia_axes, moment)))
    return rows


class GroundReaction:
    """The external loads on the shank and foot from their data file, linearly interpolated."""

    def __init__(self, osim, path, external):
        table = osim.Storage(path)
        names = table.getColumnLabels()
        labels = [str(names.get(i)) for i in range(names.getSize())]
        self.times = [table.getStateVector(i).getTime() for i in range(table.getSize())]
        data = [[table.getStateVector(i).getData().get(j) for j in range(len(labels) - 1)]
                for i in range(table.getSize())]

        def column(name):
            if name not in labels:
                raise InputProblem(f"{path}: no column {name}")
            j = labels.index(name) - 1
            return [row[j] for row in data]

        zero = [0.0] * len(self.times)

        def columns(prefix):
            # An ExternalForce may leave its torque (or point) identifier empty: none.
            if not prefix.strip():
                return [zero, zero, zero]
            return [column(prefix.strip() + axis) for axis in "xyz"]

        self.loads = []
        for fid, pid, tid in external:
            self.loads.append(tuple(columns(prefix) for prefix in (fid, pid, tid)))

    def at(self, t):
        import bisect
        i = min(max(bisect.bisect_right(self.times, t) - 1, 0), len(self.times) - 2)
        w = (t - self.times[i]) / (self.times[i + 1] - self.times[i])
        out = []
        for load in self.loads:
            out.append(tuple([c[i] + w * (c[i + 1] - c[i]) for c in part] for part in load))
        return out


def vec(v):
    return [v.get(0), v.get(1), v.get(2)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def angular_velocity(before, after, now, h):
    """omega from the body's axes in ground (columns of R): [omega]x = dR/dt R^T."""
    rdot = [[(after[j][i] - before[j][i]) / (2 * h) for j in range(3)] for i in range(3)]
    r = [[now[j][i] for j in range(3)] for i in range(3)]
    w = [[sum(rdot[i][k] * r[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
    return [0.5 * (w[2][1] - w[1][2]), 0.5 * (w[0][2] - w[2][0]), 0.5 * (w[1][0] - w[0][1])]


def spatial_momentum(axes, inertia, omega):
    """The angular momentum about the centre of mass, in ground: R I R^T omega."""
    r = [[axes[j][i] for j in range(3)] for i in range(3)]
    body = [sum(r[k][i] * omega[k] for k in range(3)) for i in range(3)]
    spun = [sum(inertia[i][k] * body[k] for k in range(3)) for i in range(3)]
    return [sum(r[i][k] * spun[k] for k in range(3)) for i in range(3)]


def in_frame(axes, v):
    return [sum(axes[i][k] * v[k] for k in range(3)) for i in range(3)]


def write_balance(path, rows, tibia, below):
    with open(path, "w", encoding="utf-8") as f:
        f.write("balance\nversion=1\n")
        f.write(f"nRows={len(rows)}\nnColumns=7\ninDegrees=no\n")
        f.write(
            "The load on the tibia across the knee from the Newton-Euler balance of "
            f"{', '.join(below)}: F = sum m (a - g) - sum F_ext, M_K = sum [(c - K) x m (a - g) "
            "+ dH/dt] - sum [(p - K) x F_ext + T_ext], K the tibia's origin, in the frame of "
            f"{tibia}; the coordinates low-pass filtered and splined as OpenSim's Inverse "
            "Dynamics tool reads them, accelerations and angular momentum rates by central "
            "differences (h = 1 ms), the external loads linearly interpolated. N and N*m.\n"
        )
        f.write("endheader\n")
        f.write("time\tfx\tfy\tfz\tmx\tmy\tmz\n")
        for t, force, moment in rows:
            f.write("\t".join(f"{v:.10g}" for v in [t, *force, *moment]) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
