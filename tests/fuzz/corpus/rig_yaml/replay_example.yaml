# Replaying a recording as a rig. Make one with
#   eyehand dump --rig assets/rigs/sim.yaml --frames 100 --out out/dump --record out/recording
# then run any command with --rig assets/rigs/replay_example.yaml (or --rig out/recording).
# Observations, stamps and sequence numbers are the recorded ones; commands are
# accepted but change nothing; stepping past the end returns end_of_stream.
name: replay
seed: 1
tick: 0.040

backends:
  replay:
    recording: ../../out/recording   # relative to this file

components:
  arm: {backend: replay}
  head: {backend: replay}
  gripper: {backend: replay}
  stereo: {backend: replay}
