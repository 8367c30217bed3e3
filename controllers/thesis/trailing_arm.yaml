# Thesis Ch. 9 (C code G.2): the trailing-arm half car's numerical structure U2 (eq. 9.1, after
# model reduction) and its H-infinity controller K1 (eq. 9.2), u = K1 (U2 y) (controllers.md §10).
# The structure and controller are in the listing G.1 conventions: y_L = [zs_ddot down,
# phi3_ddot (nose up), D1, D2 (extension)], U_L enters the strut law as E = gamma U_L. Mapped onto
# trailing_arm.urdf's signals (docs/controllers.md): zs_ddot is up positive, so y_L = diag(-1, 1,
# 1, 1) y; vsim's actuator extension is e = -E (docs/conventions.md), so u = -U_L.
vsim_controller: 1
name: trailing_arm
description: Ch. 9 - numerical U2 (9.1) and H-infinity K1 (9.2) in the G.1 listing signs, mapped to the model's ISO signals
model: trailing_arm
inputs: [zs_ddot, phi3_ddot, D1, D2]
outputs: [u1, u2]
blocks:
  to_listing:               # [zs_ddot, phi3_ddot, D1, D2] (ISO up) -> listing [down, nose up, ext, ext]
    gain: [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  U2:                       # eq. (9.1): den = (s + 3.9793)(s + 3.7744); w_i = z_i - D_i
    tf:
      - [ {num: [0.0788, 0.3026], den: [1, 7.7537, 15.0193]},
          {num: [-0.0385, -0.1437], den: [1, 7.7537, 15.0193]}, -1, 0 ]
      - [ {num: [0.0766, 0.3068], den: [1, 7.7537, 15.0193]},
          {num: [0.0356, 0.1401], den: [1, 7.7537, 15.0193]}, 0, -1 ]
  K1:                       # eq. (9.2), polynomial form of the C code; one denominator per row
    tf:
      - [ {num: [-1.1576, -5.7234e3, -3.8177e5, -8.0420e6], den: [1, 307.7456, 3.6067e4, 7.5547e4]},
          {num: [-5.3166, -423.6377, -1.5119e4, 8.8098e3], den: [1, 307.7456, 3.6067e4, 7.5547e4]} ]
      - [ {num: [-4.9241, 126.7700, -2.9504e4, 8.8200e4], den: [1, 211.6167, 2.4511e4, 4.9896e4]},
          {num: [-22.6155, -4.5931e3, -2.9521e5, -5.2791e6], den: [1, 211.6167, 2.4511e4, 4.9896e4]} ]
  to_model:                 # u = -U_L
    gain: [[-1, 0], [0, -1]]
controller: {series: [to_listing, U2, K1, to_model]}
