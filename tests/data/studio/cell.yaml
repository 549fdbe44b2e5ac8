# The studio tests' cell: a KUKA KR 16-2 and the NIST CTC 01 part (copied next to this file by the tests).
version: 1
name: studio test cell
robot:
  id: kuka_kr16_2
  base: {xyz: [0, 0, 0]}     # the robot stands at the world origin
tool:
  name: spindle
  tcp: {xyz: [0, 0, 200]}    # mm
work_object:
  user_frame: {xyz: [1100, 0, 300]}
workpiece:
  file: nist_ctc_01_asme1_rd.stp
paths:
  # the hexagon on top of the boss
  - name: hexagon_top
    select: {face_loop: {face: 67, loop: outer}}
    step: 2
    speed: 30
