# Landing board for ~board_file: tags of one family on the pad, sizes = edge of the
# black square (m), (x, y) = tag centre in the pad frame (m, z up out of the pad,
# tag image right = +x, up = +y). The tags' printed white borders must not overlap.
family: tag36h11
pad_size: 1.0            # m, edge of the white pad
tags:
  - {id: 0, size: 0.38, x: 0.0, y: 0.25}    # seen from ~10 m down to ~0.8 m
  - {id: 2, size: 0.15, x: 0.0, y: -0.30}   # middle range
  - {id: 1, size: 0.06, x: 0.0, y: -0.07}   # next to the centre: in view at touchdown
