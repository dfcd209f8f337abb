"""Scale and Inverse Kinematics of the Rajagopal 2015 walking trial, by OpenSim.

Runs, as the pipeline's own makeSimulation.m does, in a copy of opensim-org/opensim-models'
Pipelines/Rajagopal folder given as the only argument (with Models/Rajagopal/Rajagopal2016.osim
copied to generic_unscaled.osim beside it): Scale (scale_setup_walk_scaleOnly.xml, then
scale_setup_walk.xml) and IK (ik_setup_walk.xml). The scaled model is Scale/subject_scaled_walk.osim,
the motion IK/results_walk/ik_output_walk.mot.
"""

import os
import sys

import opensim as osim


def run(folder, setup, tool):
    here = os.getcwd()
    os.chdir(folder)
    try:
        if not tool(setup).run():
            sys.exit(f"{setup} did not run")
    finally:
        os.chdir(here)


def main(pipeline):
    osim.Logger.removeFileSink()  # not an opensim.log in the working folder
    osim.Logger.setLevelString("error")
    scale = os.path.join(pipeline, "Scale")
    run(scale, "scale_setup_walk_scaleOnly.xml", osim.ScaleTool)
    run(scale, "scale_setup_walk.xml", osim.ScaleTool)
    ik = os.path.join(pipeline, "IK")
    os.makedirs(os.path.join(ik, "results_walk"), exist_ok=True)
    run(ik, "ik_setup_walk.xml", osim.InverseKinematicsTool)


if __name__ == "__main__":
    main(sys.argv[1])
