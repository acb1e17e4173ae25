# wedgeview bench chart: frame time against wedge count as the scene grows (thesis 4.5).
# Variables (gnuplot -e): csv, the frame_time_vs_wedges.csv file
#   (casters,wedges,method,frame_ms,draw_calls); methods, the methods as words; bases,
#   for each method the 1-based index of the method it renders (its own, or for a "+lod"
#   series the method's with LOD off), so that both share a colour: solid with filled
#   markers off, dashed with open ones on the LOD asset.
set datafile separator ','
set key top left
set logscale xy
set grid
set xlabel 'wedges in the scene (all lights)'
set ylabel 'frame time (ms, median)'
set title 'Frame time against wedge count as the scene grows (thesis 4.5)'
base(i) = int(word(bases, i))
marker(i) = base(i) == 1 ? 4 : 2 * base(i) + (base(i) == i ? 1 : 0)
dash(i) = base(i) == i ? 1 : 2
plot for [i=1:words(methods)] csv u (strcol(3) eq word(methods, i) ? $2 : 1/0):4 \
  w lp pt marker(i) lc base(i) dt dash(i) t word(methods, i)
