# lutgen chart: coverage-table error against table size.
# Variables (gnuplot -e): csv, the error_vs_bytes.csv file
#   (kind,param,light,n,bytes,max_error,rms_error,series); series, the series names
#   (column 8) in plotting order.
set datafile separator ','
set key outside right top box
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set offsets 0, graph 0.12, 0, 0
set xlabel 'table size (bytes, HALF)'
set ylabel 'abs error against the closed form'
set title "Coverage table error against size; goal 1/256 at 128 KiB (sphere), 2 MiB (4D)\n(as in every chart: filled marker, solid line: RMS; open marker, dashed line: max)"
set arrow from 131072, graph 0 to 131072, graph 1 nohead dt 3 lc rgb '#888888'
set label '128 KiB (thesis budget)' at 131072, graph 0.05 offset 0.5,0 tc rgb '#666666'
set arrow from 2097152, graph 0 to 2097152, graph 1 nohead dt 3 lc rgb '#888888'
set label '2 MiB (4D budget)' at 2097152, graph 0.1 offset 0.5,0 tc rgb '#666666'
palette = '#9400d3 #009e73 #56b4e9 #e69f00 #c8b400 #0072b2 #e51e10 #000000 #8b4513 #ff69b4'
colour(i) = word(palette, (i - 1) % words(palette) + 1)
plot 1.0/256 w l dt 3 lc rgb '#aa0000' t '1/256', \
  for [i=1:words(series)] csv u (strcol(8) eq word(series, i) ? $5 : 1/0):7 \
    w lp lw 2 pt 7 lc rgb colour(i) t word(series, i).' RMS', \
  for [i=1:words(series)] csv u (strcol(8) eq word(series, i) ? $5 : 1/0):6 \
    w lp lw 2 dt 2 pt 6 lc rgb colour(i) t word(series, i).' max'
