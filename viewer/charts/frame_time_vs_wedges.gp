# wedgeview bench chart: frame time against wedge count as the scene grows (thesis 4.5).
# Variables (gnuplot -e): csv, the frame_time_vs_wedges.csv file
#   (casters,wedges,method,frame_ms,draw_calls); methods, the methods as words.
set datafile separator ','
set key top left
set logscale xy
set grid
set xlabel 'wedges in the scene (all lights)'
set ylabel 'frame time (ms, median)'
set title 'Frame time against wedge count as the scene grows (thesis 4.5)'
plot for [i=1:words(methods)] csv u (strcol(3) eq word(methods, i) ? $2 : 1/0):4 \
  w lp pt (i == 1 ? 4 : 5 + i) lc i t word(methods, i)
