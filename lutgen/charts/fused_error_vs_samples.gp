# lutgen chart: common-fused's visible-fraction error against its light sample count, on
# two overlapping squares under a 1 m light (docs/scenes.md section 10).
# Variables (gnuplot -e): csv, the fused_error_vs_samples.csv file
#   (rule,samples,penumbra_rms_error,penumbra_max_error); additive_rms and union_rms, the
#   penumbra RMS of common-exact (the additive rule) and of common-union.
set datafile separator ','
set key outside right top box
set logscale xy 2
set logscale y 10
set format y '10^{%L}'
set grid
set xlabel 'light samples per receiver point (K)'
set ylabel 'visible-fraction error against ray-traced truth (penumbra)'
set title "common-fused, two overlapping squares under a 1 m light: error against samples\n(filled: RMS, open: max; lines: the additive rule's and the exact union's RMS)"
is(rule) = strcol(1) eq rule
plot csv u (is('regression') ? $2 : 1/0):3 w lp pt 9 ps 1.5 lc rgb '#cc79a7' t 'regression on DC (wedgebake)', \
  csv u (is('regression') ? $2 : 1/0):4 w lp pt 8 ps 1.5 dt 2 lc rgb '#cc79a7' notitle, \
  csv u (is('control-variate') ? $2 : 1/0):3 w lp pt 7 ps 1.5 lc rgb '#0072b2' t 'control variate, slope -1', \
  csv u (is('control-variate') ? $2 : 1/0):4 w lp pt 6 ps 1.5 dt 2 lc rgb '#0072b2' notitle, \
  csv u (is('share') ? $2 : 1/0):3 w lp pt 5 ps 1.5 lc rgb '#e69f00' t 'share of samples at depth 0', \
  csv u (is('share') ? $2 : 1/0):4 w lp pt 4 ps 1.5 dt 2 lc rgb '#e69f00' notitle, \
  additive_rms w l lw 2 lc rgb '#e51e10' t 'common-exact (additive) RMS', \
  union_rms w l lw 2 lc rgb '#009e73' t 'common-union RMS'
