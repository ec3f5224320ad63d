var re = /'/g; var S = "\x41\u{42}" + `t ${a + `b`}`;
