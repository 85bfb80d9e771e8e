// navion_fifo: the FIFO of a navion::stream between two processes of a
// dataflow region. W-bit words, DEPTH entries (DEPTH >= 1), valid/ready on
// both sides: a word moves in a cycle where valid and ready are both high.
// A word written is readable from the next cycle; one word can enter and
// one leave in the same cycle. in_ready and out_valid come from registers
// only, so chains of processes have no combinational paths through FIFOs.
`default_nettype none
module navion_fifo #(
    parameter integer W = 8,
    parameter integer DEPTH = 2
) (
    input  wire         clk,
    input  wire         rst,
    input  wire         in_valid,
    input  wire [W-1:0] in_data,
    output wire         in_ready,
    output wire         out_valid,
    output wire [W-1:0] out_data,
    input  wire         out_ready
);
  localparam integer AW = DEPTH > 1 ? $clog2(DEPTH) : 1;
  localparam integer LASTI = DEPTH - 1;
  localparam [AW-1:0] LAST = LASTI[AW-1:0];
  localparam [AW:0] FULL = DEPTH[AW:0];
  reg [W-1:0] mem[0:DEPTH-1];
  reg [AW-1:0] rd, wr;
  reg [AW:0] count;
  wire push = in_valid && in_ready;
  wire pop = out_valid && out_ready;
  assign in_ready  = count != FULL;
  assign out_valid = count != {(AW + 1) {1'b0}};
  assign out_data  = mem[rd];
  always @(posedge clk) begin
    if (push) mem[wr] <= in_data;
  end
  always @(posedge clk) begin
    if (rst) begin
      rd <= {AW{1'b0}};
      wr <= {AW{1'b0}};
      count <= {(AW + 1) {1'b0}};
    end else begin
      if (push) wr <= wr == LAST ? {AW{1'b0}} : wr + 1'b1;
      if (pop) rd <= rd == LAST ? {AW{1'b0}} : rd + 1'b1;
      if (push && !pop) count <= count + 1'b1;
      else if (pop && !push) count <= count - 1'b1;
    end
  end
endmodule
`default_nettype wire
