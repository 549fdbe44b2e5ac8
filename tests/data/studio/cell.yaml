# The studio tests' cell: a KUKA KR 16-2 and the NIST CTC 01 part (linked next to this file by the tests).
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
  # an inner loop of the top face (8 edges)
  - name: inner_loop
    select: {face_loop: {face: 3, loop: 11}}
    step: 2
    speed: 30
