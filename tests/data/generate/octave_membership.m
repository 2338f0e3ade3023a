% Membership values computed by GNU Octave's fuzzy-logic-toolkit, for tests/data/.
%
%   octave-cli --quiet octave_membership.m CASES.csv OUT.csv
%
% CASES: type,params,x with MATLAB names (trimf, gaussmf, ...) and MATLAB's parameter order, as
% written by membership_cases.py. Each value is the toolkit's function (trimf.m, gaussmf.m, ...)
% evaluated at x; parameters and x are echoed as read. Numbers are printed with %.17g.
pkg load fuzzy-logic-toolkit
args = argv();
cases = args{1};
out = args{2};
fin = fopen(cases, 'r');
fout = fopen(out, 'w');
fgetl(fin);  % header
fprintf(fout, 'source,type,params,x,mu\n');
while true
  line = fgetl(fin);
  if ~ischar(line), break; end
  if isempty(line), continue; end
  f = strsplit(line, ',');
  params = str2double(strsplit(strtrim(f{2}), ' '));
  x = str2double(f{3});
  mu = feval(f{1}, x, params);
  fprintf(fout, 'octave,%s,%s,%s,%.17g\n', f{1}, f{2}, f{3}, mu);
end
fclose(fin);
fclose(fout);
