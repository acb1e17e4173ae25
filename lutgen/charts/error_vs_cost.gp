# lutgen chart: per-edge coverage error against CPU cost, one colour per term.
# Variables (gnuplot -e): csv, the error_vs_cost.csv file
#   (method,ns_per_lookup,max_error,rms_error); terms, how many rows; term1, term2 ...
#   each row's method label.
set datafile separator ','
set key outside right top box
set logscale xy
set format y '10^{%L}'
set grid
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
set xlabel 'CPU cost per edge term (ns, single thread, includes the line set-up)'
set ylabel 'abs error against the closed form'
set title 'Per-edge coverage: error against cost on the CPU (filled: RMS, open: max)'
term(i) = value(sprintf('term%d', i))
plot for [i=1:terms] csv u (strcol(1) eq term(i) ? $2 : 1/0):4 w p pt 7 ps 2 lc i t term(i), \
  for [i=1:terms] csv u (strcol(1) eq term(i) ? $2 : 1/0):3 w p pt 6 ps 2 lc i notitle, \
  NaN w p pt 7 ps 2 lc rgb 'black' t 'RMS', \
  NaN w p pt 6 ps 2 lc rgb 'black' t 'max'
