# Transcribed by tools/import_robots.py; every number's source is under `sources`.
id: mitsubishi_rv6s
name: Mitsubishi RV-6S
maker: Mitsubishi Electric
brand: mitsubishi
kind: opw
parameters:
  a1: 0.085
  a2: -0.1
  b: 0.0
  c1: 0.35
  c2: 0.28
  c3: 0.315
  c4: 0.085
offsets_deg:
- 0.0
- 0.0
- -90.0
- 0.0
- 0.0
- 180.0
sign_corrections:
- 1
- 1
- 1
- 1
- 1
- 1
joint_limits_deg:
- - -170.0
  - 170.0
- - -92.0
  - 135.0
- - -107.0
  - 166.0
- - -160.0
  - 136.0
- - -120.0
  - 120.0
- - -360.0
  - 360.0
max_speed_deg_s:
- 401.0
- 321.0
- 401.0
- 352.0
- 450.0
- 660.0
home_deg:
- 0
- 0
- 90
- 0
- 90
- 0
controller_base_m:
- 0.0
- 0.0
- 0.0
status: unverified (ARTE; ARTE has copy-paste errors elsewhere, e.g. IRB120 speeds, UR5e limits)
sources:
  all: 4rtur1t0/ARTE:robots/MITSUBISHI/rv-6s/parameters.m (commit a8df0b12)
  payload: 'rated payload in the model designation (Mitsubishi RV-6S: 6 kg), as on the maker''s data sheet'
  parameters: 4rtur1t0/ARTE:robots/MITSUBISHI/rv-6s/parameters.m (commit a8df0b12); OPW parameters derived from the ARTE standard
    DH set (theta = [q1, q2 - pi/2, q3, q4, q5, q6]) as a1 = a_1, a2 = -a_3, b = 0, c1 = d_1, c2 = a_2, c3 = d_4, c4 = d_6,
    offsets [0, 0, -90, 0, 0, 180] deg, signs +1; the OPW FK equals that DH chain (frame 6 = tool0) to 1e-12 m (tools/import_robots.py
    checks it, tests/robots/test_robots.py repeats it). The ARTE numbers themselves are unverified.
  home: forearm horizontal, flange down (a common MELFA safe position)
  controller_base: MELFA base coordinate system origin at the J1 axis rotation centre on the bottom of the robot (Mitsubishi
    CR750/CR760-D instruction manual, MELFA-BASIC V 4.5.1 'About the robot's coordinate system')
  transcribed_from: shared/data/robots.yaml and tools/robot_datasheets.yaml (RobSim project data, compiled from the sources
    above)
payload_kg: 6
data_status:
  controller_base: published
  joint_limits: unverified
  max_speed: unverified
notes: 'Same DH template as ARTE ABB models -> OPW candidate: a1=a_1, a2=-a_3, c1=d_1, c2=a_2, c3=d_4, c4=d_6 (unverified
  signs/offsets).'
