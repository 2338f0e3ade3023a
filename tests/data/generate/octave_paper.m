% The paper's engines evaluated by GNU Octave's fuzzy-logic-toolkit (evalfis, 101 points: its
% default), for tests/data/paper_octave101.csv.
%
%   cd tests/data && octave-cli --quiet generate/octave_paper.m
%
% Reads engines/{kp,ki,kd,flc}.fis and paper_points.csv (written by paper_reference.py); writes
% paper_octave101.csv: engine,defuzzifier,e,de,value with %.17g. Centroid for the four engines,
% and mom, som, lom for kp. The toolkit's bisector is left out: its defuzz.m returns the sample
% index of the bisector, not its abscissa (fuzzy-logic-toolkit 0.4.6), so it is not a reference.
pkg load fuzzy-logic-toolkit
pts = dlmread('paper_points.csv', ',', 1, 0);
fout = fopen('paper_octave101.csv', 'w');
fprintf(fout, 'engine,defuzzifier,e,de,value\n');
jobs = {'kp', {'centroid', 'mom', 'som', 'lom'}; 'ki', {'centroid'}; 'kd', {'centroid'}; ...
        'flc', {'centroid'}};
for j = 1:rows(jobs)
  name = jobs{j, 1};
  fis = readfis(fullfile('engines', [name '.fis']));
  methods = jobs{j, 2};
  for m = 1:numel(methods)
    fis.defuzzMethod = methods{m};
    y = evalfis(pts, fis, 101);
    for i = 1:rows(pts)
      fprintf(fout, '%s,%s,%.17g,%.17g,%.17g\n', name, methods{m}, pts(i, 1), pts(i, 2), y(i));
    end
  end
end
fclose(fout);
