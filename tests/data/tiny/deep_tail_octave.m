% Makes deep_tail_octave.csv: the Octave fuzzy-logic-toolkit's (0.4.6) evalfis of deep_tail.fis with
% each defuzzification method, at inputs whose firing degree exp(-x^2/2) runs from 1 to about 1e-31
% (x = 0 .. 12 by 1; 1e-28 near x = 11.3). The file has two rules (the second at weight 0.5, which max
% aggregation hides): the toolkit aggregates a single rule over its whole row.
% Run: octave-cli --no-gui deep_tail_octave.m (in this folder).
pkg load fuzzy-logic-toolkit
fis = readfis('deep_tail.fis');
methods = {'centroid', 'bisector', 'mom', 'som', 'lom'};
x = [0:11, 11.3, 12]';
f = fopen('deep_tail_octave.csv', 'w');
fprintf(f, 'method,x,degree,speed\n');
for m = 1:numel(methods)
  fis.defuzzMethod = methods{m};
  y = evalfis(x, fis);
  for i = 1:numel(x)
    fprintf(f, '%s,%.17g,%.17g,%.17g\n', methods{m}, x(i), exp(-x(i)^2 / 2), y(i));
  end
end
fclose(f);
