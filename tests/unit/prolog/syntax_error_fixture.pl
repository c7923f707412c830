ok_fact(1).

% the next clause has a syntax error
broken(:- .
after_error(1).
