frames: 0x10
seed: 010
distance_m: [0.01, 3]
background: 2.png
gain: .inf
frames: 3
