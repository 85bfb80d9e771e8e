// navion_clock_gate: a clock gate for one sub-module instance (rtl_gen
// --clock-gate). gclk follows clk in every cycle whose enable was high at the
// preceding falling edge of clk. The enable is sampled on the falling edge, so
// it may change after a rising edge without a glitch on gclk, and it has half
// a cycle to settle. An ASIC flow maps the module to its library's
// integrated clock-gating cell; an FPGA flow builds without --clock-gate.
`default_nettype none
module navion_clock_gate (
  input  wire clk,
  input  wire en,
  output wire gclk
);
  reg en_low;
  always @(negedge clk) en_low <= en;
  assign gclk = clk & en_low;
endmodule
`default_nettype wire
