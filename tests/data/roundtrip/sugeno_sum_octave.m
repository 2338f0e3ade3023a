% Makes sugeno_sum_octave.csv: evalfis of the Octave fuzzy-logic-toolkit (0.4.6) on sugeno_sum.fis
% at x = 0, 1, ..., 10.  Run: octave-cli --no-gui sugeno_sum_octave.m (in this folder).
pkg load fuzzy-logic-toolkit
fis = readfis('sugeno_sum.fis');
x = (0:10)';
y = evalfis(x, fis);
f = fopen('sugeno_sum_octave.csv', 'w');
fprintf(f, 'x,y\n');
for i = 1:numel(x)
  fprintf(f, '%.17g,%.17g\n', x(i), y(i));
end
fclose(f);
