% GNU Octave's fuzzy-logic-toolkit (readfis + evalfis) on the files of tests/data/fis_wild/ (written
% by generate/fis_wild.py), for tests/data/fis_wild/octave.csv, the reference of test_fis_wild.cpp.
%
%   cd tests/data && octave-cli --quiet generate/octave_fis_wild.m
%
% Points: the 11 x 11 grid over [0, 10] x [0, 1] (step 1 and 0.1, so the degenerate terms' corners
% 0, 5, 10 and 0, 0.5, 1 are on it). Every file is a Takagi-Sugeno system (wtaver), which evalfis
% computes exactly. Rows: file,x1,x2,y with %.17g; a file readfis or evalfis refuses is one row
% file,error,<message> (the test then checks that the engine reads it as MATLAB does instead).
pkg load fuzzy-logic-toolkit
% The toolkit refuses names with spaces, lower-case sections, DisableStructuralChecks and the
% degenerate triangles that MATLAB reads (the test checks those files against plain.fis's values and
% closed forms); listed here, they give 'error' rows.
files = {'plain', 'names_utf8', 'names_cp1250', 'names_cp1254', 'mf_params', ...
         'names_ascii', 'lowercase_sections', 'r2018b_keys', 'degenerate_terms'};
out = fopen(fullfile('fis_wild', 'octave.csv'), 'w');
fprintf(out, 'file,x1,x2,y\n');
for k = 1:numel(files)
  try
    fis = readfis(fullfile('fis_wild', [files{k} '.fis']));
    for a = 0:10
      for b = 0:10
        x = [a, b / 10];
        y = evalfis(x, fis);
        fprintf(out, '%s,%.17g,%.17g,%.17g\n', files{k}, x(1), x(2), y);
      end
    end
  catch err
    msg = strrep(strrep(err.message, ',', ';'), "\n", ' ');
    fprintf(out, '%s,error,%s\n', files{k}, msg);
  end
end
fclose(out);
