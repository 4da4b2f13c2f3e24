% test_leapflap (CLI, SRC): the MEX gateway against the CLI (the same JSON numbers bit
% for bit, the same config dump and sweep CSV), its error path (the library's message,
% the process usable, nothing left open), run by ctest -R octave_mex.
function test_leapflap (cli, src)
  ini = fullfile (src, 'examples', 'paper.ini');
  out = tempname ();
  % 1. the leap equals `leapflap leap --json`: both decoded by the same strtod
  cmd = sprintf ('"%s" leap --config "%s" --set spring.stiffness_Nm_per_radian=2 --json --no-figures --out "%s"', cli, ini, out);
  [rc, text] = system (cmd);
  assert (rc, 0);
  ref = leapflap_mex ('json', text);
  [r, s] = leapflap_leap (ini, 'spring.stiffness_Nm_per_radian', 2.0);
  assert (isequal (r, ref), 'leap result differs from the CLI JSON');
  assert (r.lifted_off && r.liftoff_speed_m_s > 0);
  assert (isequal (fieldnames (r), fieldnames (ref)));
  % the series equals leap.csv to its 10 printed digits
  tab = dlmread (fullfile (out, 'leap.csv'), ',', 1, 0);
  assert (size (tab, 1), numel (s.t_s));
  assert (max (abs (s.speed_m_s - tab(:, 13)) ./ max (abs (tab(:, 13)), 1e-300)) <= 5.1e-10);
  % jsondecode (Octave's own parser) agrees too
  j = jsondecode (text);
  assert (abs (j.liftoff_speed_m_s - r.liftoff_speed_m_s) <= eps (r.liftoff_speed_m_s));
  % 2. the config dump equals `leapflap config dump`
  [rc, dump] = system (sprintf ('"%s" config dump --config "%s" --set spring.stiffness_Nm_per_radian=2', cli, ini));
  assert (rc, 0);
  assert (strcmp (leapflap_config (ini, 'spring.stiffness_Nm_per_radian', 2.0), dump));
  % 3. a sweep equals the CLI's sweep.csv
  [rc, ~] = system (sprintf ('"%s" sweep --config "%s" --stage leap --vary spring.stiffness_Nm_per_radian=1.5,2 --out "%s/sw" 2>/dev/null', cli, ini, out));
  assert (rc, 0);
  [csv, t] = leapflap_sweep (ini, 'leap', {'spring.stiffness_Nm_per_radian=1.5,2'}, 2);
  assert (strcmp (csv, fileread (fullfile (out, 'sw', 'sweep.csv'))));
  assert (numel (t.liftoff_speed_m_s), 2);
  % 4. bad input: the library's message, and the process goes on
  bad = {{ini, 'spring.stiffness_Nm_per_radian', -1}, {ini, 'spring.nonsense', 1}, ...
         {fullfile(src, 'no-such.ini')}};
  want = {'(0, 10000]', 'nonsense', 'no-such.ini'};
  for k = 1:numel (bad)
    try
      leapflap_leap (bad{k}{:});
      error ('test:fail', 'no error for bad input %d', k);
    catch e
      assert (strcmp (e.identifier, 'leapflap:input'), e.identifier);
      assert (! isempty (strfind (e.message, want{k})), e.message);
    end
  end
  try
    leapflap_sweep (ini, 'nonsense', {'spring.stiffness_Nm_per_radian=1'}, 1);
    error ('test:fail', 'no error for a bad stage');
  catch e
    assert (strcmp (e.identifier, 'leapflap:input'), e.message);
  end
  r2 = leapflap_leap (ini, 'spring.stiffness_Nm_per_radian', 2.0);
  assert (isequal (r2, r));
  confirm_recursive_rmdir (false);
  rmdir (out, 's');
  printf ('octave_mex: all checks passed (lift-off %.17g m/s)\n', r.liftoff_speed_m_s);
end
