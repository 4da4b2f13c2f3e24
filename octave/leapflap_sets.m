% SETS = leapflap_sets (PAIRS)
% Internal: turn a cell array {key, value, ...} into 'key=value' strings for
% leapflap_mex (numbers at round-trip precision, %.17g).
function sets = leapflap_sets (pairs)
  if (mod (numel (pairs), 2) ~= 0)
    error ('leapflap:input', 'leapflap: overrides come in pairs: key, value');
  end
  sets = cell (1, numel (pairs) / 2);
  for k = 1:2:numel (pairs)
    key = pairs{k};
    v = pairs{k + 1};
    if (~ischar (key))
      error ('leapflap:input', 'leapflap: an override key must be a string');
    end
    if (ischar (v))
      txt = v;
    elseif (islogical (v))
      txt = ifelse_ (v, 'true', 'false');
    else
      txt = sprintf ('%.17g', v);
    end
    sets{(k + 1) / 2} = [key '=' txt];
  end
end

function s = ifelse_ (c, a, b)
  if (c)
    s = a;
  else
    s = b;
  end
end
