# wedgeview --difference: one panel per light of a frame's signed error against the
# reference, drawn at one pixel per frame pixel, and a colour bar with its scale. The
# colours come from the viewer (viewer/frame/difference_chart.h); this script only lays out.
# Variables (gnuplot -e): panels, the raw RGB files of the panels as words; names, the
# lights' names as words; width, height, the frame's size; scale, the colour bar's end;
# bar, the raw RGB file of the bar (2 x 256, from -scale up); gap, bar_width, top, bottom,
# the layout in pixels; total_width, total_height, the PNG's size.
unset key
set multiplot title sprintf("frame - reference of the visible fraction, one panel per light\nblue: too dark, red: too bright, white: exact; grey: no surface or out of range; clipped at %g", scale) noenhanced
x(px) = px / total_width
y(py) = py / total_height
# One logical line: gnuplot 5.4 reads no multi-line block from standard input.
do for [i=1:words(panels)] { \
  left = gap + (i - 1) * (width + gap); \
  set lmargin at screen x(left); \
  set rmargin at screen x(left + width); \
  set bmargin at screen y(bottom); \
  set tmargin at screen y(bottom + height); \
  set title word(names, i) noenhanced; \
  unset border; \
  unset tics; \
  set xrange [-0.5:width - 0.5]; \
  set yrange [-0.5:height - 0.5]; \
  plot word(panels, i) binary array=(width, height) format='%uchar%uchar%uchar' flipy with rgbimage \
}
left = gap + words(panels) * (width + gap)
set lmargin at screen x(left)
set rmargin at screen x(left + bar_width)
set bmargin at screen y(bottom)
set tmargin at screen y(bottom + height)
unset title
set border
set xrange [-0.5:0.5]
set yrange [-scale:scale]
unset xtics
unset ytics
set y2label 'frame - reference' noenhanced
set y2tics
set y2range [-scale:scale]
plot bar binary array=(2, 256) dx=0.5 dy=(2.0 * scale / 256) origin=(-0.5, -scale) format='%uchar%uchar%uchar' with rgbimage
unset multiplot
