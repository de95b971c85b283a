name: bare
map: {bounds: {min: [0, 0, 0], max: [1, 1, 1]}, resolution: 0.5}
ugv: {position: [0.5, 0.5, 0]}
