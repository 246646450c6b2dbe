image: malaga-cs-fac-building.png
resolution: 0.05
origin: [-29, -40, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: scale
