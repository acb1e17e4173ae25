# wedgeview bench chart: RMS error against frame time for every method and coverage.
# One colour per method (a line in the key), one marker per coverage evaluation (a black
# marker in the key); the reference's sample series is a labelled line with a marker,
# the open circle, that no coverage uses.
# Variables (gnuplot -e): csv, the speed_vs_accuracy.csv file
#   (method,kind,frame_ms,rms,...,family,coverage); truth, the truth's samples;
#   methods, the GPU methods as words; coverages, the coverage evaluations as words
#   (the csv's coverage column); coverage1, coverage2 ... a legend line for each;
#   fused, the light-sampling method whose labels end in "-SAMPLES", and fused_range and
#   reference_range, the sample counts its runs and the reference's series span.
set datafile separator ','
set key outside right top box
set logscale xy
set grid
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'frame time (ms, median; reference: CPU ray casting)'
set ylabel 'RMS error of the visible fraction against the truth'
set title sprintf('Speed against accuracy (truth: the Embree reference at %d samples)', truth)
set offsets graph 0.05, graph 0.3, graph 0.2, graph 0.2
markers = '7 5 9 11 13 15 4 8 10 12 14'
marker(j) = int(word(markers, (j - 1) % words(markers) + 1))
is(i, j) = strcol(10) eq word(methods, i) && strcol(11) eq word(coverages, j)
# The light-sampling method's points lie at nearly one frame time, where text labels would
# overlap, so its sample count is the marker's size (1.65 at 8 samples, 0.35 more with
# each doubling), said in the key.
fused_samples(row) = int(substr(strcol(1), strlen(fused) + 2, strlen(strcol(1))))
fused_size(row) = strcol(10) eq fused ? 0.6 + 0.35 * log(fused_samples(row)) / log(2) : 1
plot for [i=1:words(methods)] for [j=1:words(coverages)] \
    csv u (is(i, j) && strcol(10) ne fused ? $3 : 1/0):4 w p pt marker(j) ps 2 lc i notitle, \
  for [i=1:words(methods)] for [j=1:words(coverages)] \
    csv u (is(i, j) && strcol(10) eq fused ? $3 : 1/0):4:(fused_size(0)) \
    w p pt marker(j) ps variable lc i notitle, \
  for [i=1:words(methods)] NaN w l lw 4 lc i t word(methods, i), \
  for [j=1:words(coverages)] NaN w p pt marker(j) ps 2 lc rgb 'black' \
    t value(sprintf('coverage%d', j)) noenhanced, \
  NaN w p pt 4 ps 1.65 lc rgb 'black' t fused.': the larger, the more samples ('.fused_range.')', \
  csv u (strcol(2) eq 'reference' ? $3 : 1/0):4 w lp pt 6 ps 1.5 lc rgb '#d62728' t 'reference, '.reference_range.' samples', \
  csv u (strcol(2) eq 'reference' ? $3 : 1/0):4:1 w labels left rotate by 30 offset 0.8,0.6 font ',8' noenhanced notitle
