# lutgen chart: coverage-table error against table size.
# Variables (gnuplot -e): csv, the error_vs_bytes.csv file
#   (kind,param,n,bytes,max_error,rms_error).
set datafile separator ','
set key outside right top box
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set offsets 0, graph 0.12, 0, 0
set xlabel 'table size (bytes, HALF)'
set ylabel 'abs error against the closed form'
set title 'Coverage table error against size (solid: max, dashed: RMS); goal 1/256 at 128 KiB'
set arrow from 131072, graph 0 to 131072, graph 1 nohead dt 3 lc rgb '#888888'
set label '128 KiB (thesis budget)' at 131072, graph 0.05 offset 0.5,0 tc rgb '#666666'
tables = 'thesis angle angle-sorted disk rect'
kinds = 'sphere3d sphere3d sphere3d ama4d ama4d'
colours = '1 2 3 4 7'
plot 1.0/256 w l dt 3 lc rgb '#aa0000' t '1/256', \
  for [i=1:words(tables)] csv u (strcol(2) eq word(tables, i) ? $4 : 1/0):5 \
    w lp lw 2 pt 7 lc int(word(colours, i)) t word(kinds, i).' '.word(tables, i).' max', \
  for [i=1:words(tables)] csv u (strcol(2) eq word(tables, i) ? $4 : 1/0):6 \
    w lp lw 2 dt 2 pt 6 lc int(word(colours, i)) t word(kinds, i).' '.word(tables, i).' rms'
