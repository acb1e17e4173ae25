# lutgen chart: shadow methods' visible-fraction error against CPU cost per point.
# One colour per edge term, one marker per projection (filled: penumbra RMS, open: max).
# Variables (gnuplot -e): csv, the method_error_vs_cost.csv file
#   (method,ns_per_point,penumbra_rms_error,penumbra_max_error,projection,term);
#   terms, the edge terms as words.
set datafile separator ','
set key outside right top box
# Costs span decades (a table lookup to a ray-traced sum), so both axes are logarithmic.
set logscale xy
set format y '10^{%L}'
set grid
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
set xlabel 'CPU cost per receiver point (ns, single thread)'
set ylabel 'visible-fraction error against ray-traced truth (penumbra)'
set title "Shadow methods, square occluder under a light of radius 1.5: error against cost\n(colour: edge term; circle: common plane, triangle: thesis projection; filled: RMS, open: max)"
is(i, projection) = strcol(6) eq word(terms, i) && strcol(5) eq projection
palette = '#9400d3 #009e73 #56b4e9 #e69f00 #c8b400 #0072b2 #e51e10 #8b4513 #ff69b4 #00bfc4'
colour(i) = word(palette, (i - 1) % words(palette) + 1)
plot for [i=1:words(terms)] csv u (is(i, 'common') ? $2 : 1/0):3 w p pt 7 ps 2 lc rgb colour(i) t word(terms, i), \
  for [i=1:words(terms)] csv u (is(i, 'common') ? $2 : 1/0):4 w p pt 6 ps 2 lc rgb colour(i) notitle, \
  for [i=1:words(terms)] csv u (is(i, 'thesis') ? $2 : 1/0):3 w p pt 9 ps 2 lc rgb colour(i) notitle, \
  for [i=1:words(terms)] csv u (is(i, 'thesis') ? $2 : 1/0):4 w p pt 8 ps 2 lc rgb colour(i) notitle, \
  NaN w p pt 7 ps 2 lc rgb 'black' t 'common plane, RMS', \
  NaN w p pt 6 ps 2 lc rgb 'black' t 'common plane, max', \
  NaN w p pt 9 ps 2 lc rgb 'black' t 'thesis projection, RMS', \
  NaN w p pt 8 ps 2 lc rgb 'black' t 'thesis projection, max'
