# The next Align's markers are hidden for 2.5 s (MARKERS_NOT_VISIBLE; a retry after it succeeds).
faults:
  - {type: MARKERS_OCCLUDED, next: align, duration: 2.5}
