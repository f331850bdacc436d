%YAML 1.2
---
seed: &s 3
duration_s: *s
vehicle: &v {start: [1, 1, 3]}
? platform
: {motion: "static", size: !!float 2}
tag: {id: 0x1f, size: 1e-1}
...
