"""An FMU state serialized by one process and restored by another continues exactly as an
uninterrupted run (fmpy's FMU2Slave, two Python processes)."""

import json
import math
import pathlib
import subprocess
import sys

SCRIPT = r'''
import json, math, sys
import fmpy
from fmpy.fmi2 import FMU2Slave
fmu_path, mode, state_file, steps = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
md = fmpy.read_model_description(fmu_path)
d = fmpy.extract(fmu_path)
vr = {v.name: v.valueReference for v in md.modelVariables}
s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="ShiftRobot", instanceName=mode)
s.instantiate()
s.setupExperiment(startTime=0.0)
s.setReal([vr["phi0"]], [76.3 * math.pi / 180])
s.setBoolean([vr["limit_block_enabled"]], [True])
s.setReal([vr["limit_block_joint_angle"]], [190.08 * math.pi / 180])
s.enterInitializationMode()
s.exitInitializationMode()
t = 0.0
trace = []
if mode == "restore":
    state = s.deSerializeFMUstate(open(state_file, "rb").read())
    s.setFMUstate(state)
    s.freeFMUstate(state)
    for k in range(steps):  # the same communication points as the saving process
        t += 1e-3
for k in range(steps):
    s.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
    t += 1e-3
    trace.append(s.getReal([vr["phi1"]])[0].hex())
if mode == "save":
    state = s.getFMUstate()
    open(state_file, "wb").write(s.serializeFMUstate(state))
    s.freeFMUstate(state)
    for k in range(steps):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
        t += 1e-3
        trace.append(s.getReal([vr["phi1"]])[0].hex())
hits = s.getInteger([vr["limit_hits"]])[0]
s.terminate()
s.freeInstance()
print(json.dumps({"trace": trace, "hits": hits}))
'''


def run(fmu_path, mode, state_file, steps):
    out = subprocess.run([sys.executable, "-c", SCRIPT, fmu_path, mode, str(state_file), str(steps)],
                         check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_state_serialized_in_one_process_restores_in_another(fmu_path, tmp_path):
    state_file = tmp_path / "state.bin"
    saver = run(fmu_path, "save", state_file, 120)  # steps 0..120, save, then 120..240
    assert state_file.stat().st_size > 0
    restorer = run(fmu_path, "restore", state_file, 120)  # restores at 120 and runs 120..240
    assert restorer["trace"] == saver["trace"][120:], "bit-identical continuation"
    assert restorer["hits"] == saver["hits"] == 1
