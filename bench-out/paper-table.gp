set terminal pngcairo size 1500,900 noenhanced
set output 'bench-out/paper-table.png'
set multiplot layout 2,3 title 'RMSE against time (64x64, single scattering; raw, reference noise included)'
set logscale xy; set xlabel 't (s)'; set ylabel 'RMSE'; set key top right
set title 'thin-g0.99'
plot 'bench-out/thin-g0.99-uni.tsv' using 1:3 skip 1 with linespoints title 'uni', 'bench-out/thin-g0.99-nee.tsv' using 1:3 skip 1 with linespoints title 'nee', 'bench-out/thin-g0.99-dirmis.tsv' using 1:3 skip 1 with linespoints title 'dirmis', 'bench-out/thin-g0.99-mis.tsv' using 1:3 skip 1 with linespoints title 'mis'
set title 'thin-g0.9'
plot 'bench-out/thin-g0.9-uni.tsv' using 1:3 skip 1 with linespoints title 'uni', 'bench-out/thin-g0.9-nee.tsv' using 1:3 skip 1 with linespoints title 'nee', 'bench-out/thin-g0.9-dirmis.tsv' using 1:3 skip 1 with linespoints title 'dirmis', 'bench-out/thin-g0.9-mis.tsv' using 1:3 skip 1 with linespoints title 'mis'
set title 'thin-chroma'
plot 'bench-out/thin-chroma-uni.tsv' using 1:3 skip 1 with linespoints title 'uni', 'bench-out/thin-chroma-nee.tsv' using 1:3 skip 1 with linespoints title 'nee', 'bench-out/thin-chroma-dirmis.tsv' using 1:3 skip 1 with linespoints title 'dirmis', 'bench-out/thin-chroma-mis.tsv' using 1:3 skip 1 with linespoints title 'mis'
set title 'dense-g0.99'
plot 'bench-out/dense-g0.99-uni.tsv' using 1:3 skip 1 with linespoints title 'uni', 'bench-out/dense-g0.99-nee.tsv' using 1:3 skip 1 with linespoints title 'nee', 'bench-out/dense-g0.99-dirmis.tsv' using 1:3 skip 1 with linespoints title 'dirmis', 'bench-out/dense-g0.99-mis.tsv' using 1:3 skip 1 with linespoints title 'mis'
set title 'dense-g0.9'
plot 'bench-out/dense-g0.9-uni.tsv' using 1:3 skip 1 with linespoints title 'uni', 'bench-out/dense-g0.9-nee.tsv' using 1:3 skip 1 with linespoints title 'nee', 'bench-out/dense-g0.9-dirmis.tsv' using 1:3 skip 1 with linespoints title 'dirmis', 'bench-out/dense-g0.9-mis.tsv' using 1:3 skip 1 with linespoints title 'mis'
set title 'dense-chroma'
plot 'bench-out/dense-chroma-uni.tsv' using 1:3 skip 1 with linespoints title 'uni', 'bench-out/dense-chroma-nee.tsv' using 1:3 skip 1 with linespoints title 'nee', 'bench-out/dense-chroma-dirmis.tsv' using 1:3 skip 1 with linespoints title 'dirmis', 'bench-out/dense-chroma-mis.tsv' using 1:3 skip 1 with linespoints title 'mis'
unset multiplot
