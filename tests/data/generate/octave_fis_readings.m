% GNU Octave's fuzzy-logic-toolkit (readfis + evalfis) on the files of tests/data/fis_readings/,
% for tests/data/fis_readings/octave.csv: the reference of the `--compat octave` reading in
% tests/fuzzy/test_fis_readings.cpp (the default mode is checked there against MATLAB's documented
% formulas).
%
%   cd tests/data && octave-cli --quiet generate/octave_fis_readings.m
%
% Rows: file,x,y with %.17g (NaN printed as NaN); an evaluation evalfis refuses is one row
% file,x,error.
pkg load fuzzy-logic-toolkit
cases = {'sugeno_same_value', [0 2 5 8 10]; ...
         'mamdani_no_rule', [0 2.5 5 6 8 9 10]; ...
         'out_of_range', [-4 0 5 10 12]};
out = fopen(fullfile('fis_readings', 'octave.csv'), 'w');
fprintf(out, 'file,x,y\n');
for k = 1:rows(cases)
  fis = readfis(fullfile('fis_readings', [cases{k, 1} '.fis']));
  for x = cases{k, 2}
    try
      y = evalfis(x, fis);
      fprintf(out, '%s,%.17g,%.17g\n', cases{k, 1}, x, y);
    catch err
      fprintf(out, '%s,%.17g,error\n', cases{k, 1}, x);
    end
  end
end
fclose(out);
