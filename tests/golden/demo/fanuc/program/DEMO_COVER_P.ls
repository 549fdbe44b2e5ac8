/PROG  DEMO_COVER_P
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "RobSim job demo";
PROG_SIZE	= 0;
CREATE		= DATE 00-01-01  TIME 00:00:00;
MODIFIED	= DATE 00-01-01  TIME 00:00:00;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 307;
MEMORY_SIZE	= 0;
PROTECT		= READ_WRITE;
TCD:  STACK_SIZE	= 0,
      TASK_PRIORITY	= 50,
      TIME_SLICE	= 0,
      BUSY_LAMP_OFF	= 0,
      ABORT_REQUEST	= 0,
      PAUSE_REQUEST	= 0;
DEFAULT_GROUP	= 1,*,*,*,*;
CONTROL_CODE	= 00000000 00000000;
/MN
   1:  PR[99]=LPOS ;
   2:  PR[99,1]=1050.000 ;
   3:  PR[99,2]=0.000 ;
   4:  PR[99,3]=300.000 ;
   5:  PR[99,4]=0.0000 ;
   6:  PR[99,5]=0.0000 ;
   7:  PR[99,6]=0.0000 ;
   8:  UFRAME[1]=PR[99] ;
   9:  PR[99]=LPOS ;
  10:  PR[99,1]=95.000 ;
  11:  PR[99,2]=0.000 ;
  12:  PR[99,3]=380.000 ;
  13:  PR[99,4]=0.0000 ;
  14:  PR[99,5]=25.0000 ;
  15:  PR[99,6]=0.0000 ;
  16:  UTOOL[1]=PR[99] ;
  17:  UFRAME_NUM=1 ;
  18:  UTOOL_NUM=1 ;
  19:J P[276] 100% FINE ;
  20:J P[1] 100% FINE ;
  21:L P[2] 100mm/sec FINE ;
  22:  DO[1]=ON ;
  23:  WAIT 0.30(sec) ;
  24:L P[3] 15mm/sec CNT1 ;
  25:L P[4] 15mm/sec CNT1 ;
  26:L P[5] 15mm/sec CNT1 ;
  27:L P[6] 15mm/sec CNT1 ;
  28:L P[7] 15mm/sec CNT1 ;
  29:L P[8] 15mm/sec CNT1 ;
  30:L P[9] 15mm/sec CNT1 ;
  31:L P[10] 15mm/sec CNT1 ;
  32:L P[11] 15mm/sec CNT1 ;
  33:L P[12] 15mm/sec CNT1 ;
  34:L P[13] 15mm/sec CNT1 ;
  35:L P[14] 15mm/sec CNT1 ;
  36:L P[15] 15mm/sec CNT1 ;
  37:L P[16] 15mm/sec CNT1 ;
  38:L P[17] 15mm/sec CNT1 ;
  39:L P[18] 15mm/sec CNT1 ;
  40:L P[19] 15mm/sec CNT1 ;
  41:L P[20] 15mm/sec CNT1 ;
  42:L P[21] 15mm/sec CNT1 ;
  43:L P[22] 15mm/sec CNT1 ;
  44:L P[23] 15mm/sec CNT1 ;
  45:L P[24] 15mm/sec CNT1 ;
  46:L P[25] 15mm/sec CNT1 ;
  47:L P[26] 15mm/sec CNT1 ;
  48:L P[27] 15mm/sec CNT1 ;
  49:L P[28] 15mm/sec CNT1 ;
  50:L P[29] 15mm/sec CNT1 ;
  51:L P[30] 15mm/sec CNT1 ;
  52:L P[31] 15mm/sec CNT1 ;
  53:L P[32] 15mm/sec CNT1 ;
  54:L P[33] 15mm/sec CNT1 ;
  55:L P[34] 15mm/sec CNT1 ;
  56:L P[35] 15mm/sec CNT1 ;
  57:L P[36] 15mm/sec CNT1 ;
  58:L P[37] 15mm/sec CNT1 ;
  59:L P[38] 15mm/sec CNT1 ;
  60:L P[39] 15mm/sec CNT1 ;
  61:L P[40] 15mm/sec CNT1 ;
  62:L P[41] 15mm/sec CNT1 ;
  63:L P[42] 15mm/sec CNT1 ;
  64:L P[43] 15mm/sec CNT1 ;
  65:L P[44] 15mm/sec CNT1 ;
  66:L P[45] 15mm/sec CNT1 ;
  67:L P[46] 15mm/sec CNT1 ;
  68:L P[47] 15mm/sec CNT1 ;
  69:L P[48] 15mm/sec CNT1 ;
  70:L P[49] 15mm/sec CNT1 ;
  71:L P[50] 15mm/sec CNT1 ;
  72:L P[51] 15mm/sec CNT1 ;
  73:L P[52] 15mm/sec CNT1 ;
  74:L P[53] 15mm/sec CNT1 ;
  75:L P[54] 15mm/sec CNT1 ;
  76:L P[55] 15mm/sec CNT1 ;
  77:L P[56] 15mm/sec CNT1 ;
  78:L P[57] 15mm/sec CNT1 ;
  79:L P[58] 15mm/sec CNT1 ;
  80:L P[59] 15mm/sec CNT1 ;
  81:L P[60] 15mm/sec CNT1 ;
  82:L P[61] 15mm/sec CNT1 ;
  83:L P[62] 15mm/sec CNT1 ;
  84:L P[63] 15mm/sec CNT1 ;
  85:L P[64] 15mm/sec CNT1 ;
  86:L P[65] 15mm/sec CNT1 ;
  87:L P[66] 15mm/sec CNT1 ;
  88:L P[67] 15mm/sec CNT1 ;
  89:L P[68] 15mm/sec CNT1 ;
  90:L P[69] 15mm/sec CNT1 ;
  91:L P[70] 15mm/sec CNT1 ;
  92:L P[71] 15mm/sec CNT1 ;
  93:L P[72] 15mm/sec CNT1 ;
  94:L P[73] 15mm/sec CNT1 ;
  95:L P[74] 15mm/sec CNT1 ;
  96:L P[75] 15mm/sec CNT1 ;
  97:L P[76] 15mm/sec CNT1 ;
  98:L P[77] 15mm/sec FINE ;
  99:  DO[1]=OFF ;
 100:L P[78] 100mm/sec FINE ;
 101:J P[277] 100% CNT50 ;
 102:J P[79] 100% FINE ;
 103:L P[80] 100mm/sec FINE ;
 104:  DO[1]=ON ;
 105:  WAIT 0.30(sec) ;
 106:L P[81] 10mm/sec CNT1 ;
 107:L P[82] 10mm/sec CNT1 ;
 108:L P[83] 10mm/sec CNT1 ;
 109:L P[84] 10mm/sec CNT1 ;
 110:L P[85] 10mm/sec CNT1 ;
 111:L P[86] 10mm/sec CNT1 ;
 112:L P[87] 10mm/sec CNT1 ;
 113:L P[88] 10mm/sec CNT1 ;
 114:L P[89] 10mm/sec CNT1 ;
 115:L P[90] 10mm/sec CNT1 ;
 116:L P[91] 10mm/sec CNT1 ;
 117:L P[92] 10mm/sec CNT1 ;
 118:L P[93] 10mm/sec CNT1 ;
 119:L P[94] 10mm/sec CNT1 ;
 120:L P[95] 10mm/sec CNT1 ;
 121:L P[96] 10mm/sec CNT1 ;
 122:L P[97] 10mm/sec CNT1 ;
 123:L P[98] 10mm/sec CNT1 ;
 124:L P[99] 10mm/sec CNT1 ;
 125:L P[100] 10mm/sec CNT1 ;
 126:L P[101] 10mm/sec CNT1 ;
 127:L P[102] 10mm/sec CNT1 ;
 128:L P[103] 10mm/sec CNT1 ;
 129:L P[104] 10mm/sec CNT1 ;
 130:L P[105] 10mm/sec CNT1 ;
 131:L P[106] 10mm/sec CNT1 ;
 132:L P[107] 10mm/sec CNT1 ;
 133:L P[108] 10mm/sec CNT1 ;
 134:L P[109] 10mm/sec CNT1 ;
 135:L P[110] 10mm/sec CNT1 ;
 136:L P[111] 10mm/sec CNT1 ;
 137:L P[112] 10mm/sec CNT1 ;
 138:L P[113] 10mm/sec CNT1 ;
 139:L P[114] 10mm/sec CNT1 ;
 140:L P[115] 10mm/sec CNT1 ;
 141:L P[116] 10mm/sec CNT1 ;
 142:L P[117] 10mm/sec CNT1 ;
 143:L P[118] 10mm/sec CNT1 ;
 144:L P[119] 10mm/sec CNT1 ;
 145:L P[120] 10mm/sec CNT1 ;
 146:L P[121] 10mm/sec CNT1 ;
 147:L P[122] 10mm/sec CNT1 ;
 148:L P[123] 10mm/sec CNT1 ;
 149:L P[124] 10mm/sec CNT1 ;
 150:L P[125] 10mm/sec CNT1 ;
 151:L P[126] 10mm/sec CNT1 ;
 152:L P[127] 10mm/sec CNT1 ;
 153:L P[128] 10mm/sec CNT1 ;
 154:L P[129] 10mm/sec CNT1 ;
 155:L P[130] 10mm/sec CNT1 ;
 156:L P[131] 10mm/sec CNT1 ;
 157:L P[132] 10mm/sec CNT1 ;
 158:L P[133] 10mm/sec CNT1 ;
 159:L P[134] 10mm/sec CNT1 ;
 160:L P[135] 10mm/sec CNT1 ;
 161:L P[136] 10mm/sec CNT1 ;
 162:L P[137] 10mm/sec CNT1 ;
 163:L P[138] 10mm/sec CNT1 ;
 164:L P[139] 10mm/sec CNT1 ;
 165:L P[140] 10mm/sec CNT1 ;
 166:L P[141] 10mm/sec CNT1 ;
 167:L P[142] 10mm/sec CNT1 ;
 168:L P[143] 10mm/sec CNT1 ;
 169:L P[144] 10mm/sec CNT1 ;
 170:L P[145] 10mm/sec CNT1 ;
 171:L P[146] 10mm/sec CNT1 ;
 172:L P[147] 10mm/sec CNT1 ;
 173:L P[148] 10mm/sec CNT1 ;
 174:L P[149] 10mm/sec CNT1 ;
 175:L P[150] 10mm/sec CNT1 ;
 176:L P[151] 10mm/sec CNT1 ;
 177:L P[152] 10mm/sec CNT1 ;
 178:L P[153] 10mm/sec CNT1 ;
 179:L P[154] 10mm/sec CNT1 ;
 180:L P[155] 10mm/sec CNT1 ;
 181:L P[156] 10mm/sec CNT1 ;
 182:L P[157] 10mm/sec CNT1 ;
 183:L P[158] 10mm/sec CNT1 ;
 184:L P[159] 10mm/sec CNT1 ;
 185:L P[160] 10mm/sec CNT1 ;
 186:L P[161] 10mm/sec CNT1 ;
 187:L P[162] 10mm/sec CNT1 ;
 188:L P[163] 10mm/sec CNT1 ;
 189:L P[164] 10mm/sec CNT1 ;
 190:L P[165] 10mm/sec CNT1 ;
 191:L P[166] 10mm/sec CNT1 ;
 192:L P[167] 10mm/sec CNT1 ;
 193:L P[168] 10mm/sec CNT1 ;
 194:L P[169] 10mm/sec CNT1 ;
 195:L P[170] 10mm/sec CNT1 ;
 196:L P[171] 10mm/sec CNT1 ;
 197:L P[172] 10mm/sec CNT1 ;
 198:L P[173] 10mm/sec CNT1 ;
 199:L P[174] 10mm/sec CNT1 ;
 200:L P[175] 10mm/sec CNT1 ;
 201:L P[176] 10mm/sec CNT1 ;
 202:L P[177] 10mm/sec CNT1 ;
 203:L P[178] 10mm/sec CNT1 ;
 204:L P[179] 10mm/sec CNT1 ;
 205:L P[180] 10mm/sec CNT1 ;
 206:L P[181] 10mm/sec CNT1 ;
 207:L P[182] 10mm/sec CNT1 ;
 208:L P[183] 10mm/sec CNT1 ;
 209:L P[184] 10mm/sec CNT1 ;
 210:L P[185] 10mm/sec CNT1 ;
 211:L P[186] 10mm/sec CNT1 ;
 212:L P[187] 10mm/sec CNT1 ;
 213:L P[188] 10mm/sec CNT1 ;
 214:L P[189] 10mm/sec CNT1 ;
 215:L P[190] 10mm/sec CNT1 ;
 216:L P[191] 10mm/sec CNT1 ;
 217:L P[192] 10mm/sec CNT1 ;
 218:L P[193] 10mm/sec CNT1 ;
 219:L P[194] 10mm/sec CNT1 ;
 220:L P[195] 10mm/sec CNT1 ;
 221:L P[196] 10mm/sec CNT1 ;
 222:L P[197] 10mm/sec CNT1 ;
 223:L P[198] 10mm/sec CNT1 ;
 224:L P[199] 10mm/sec CNT1 ;
 225:L P[200] 10mm/sec CNT1 ;
 226:L P[201] 10mm/sec CNT1 ;
 227:L P[202] 10mm/sec CNT1 ;
 228:L P[203] 10mm/sec FINE ;
 229:  DO[1]=OFF ;
 230:L P[204] 100mm/sec FINE ;
 231:J P[278] 100% CNT50 ;
 232:J P[205] 100% FINE ;
 233:L P[206] 100mm/sec FINE ;
 234:  DO[1]=ON ;
 235:  WAIT 0.30(sec) ;
 236:L P[207] 12mm/sec CNT1 ;
 237:L P[208] 12mm/sec CNT1 ;
 238:L P[209] 12mm/sec CNT1 ;
 239:L P[210] 12mm/sec CNT1 ;
 240:L P[211] 12mm/sec CNT1 ;
 241:L P[212] 12mm/sec CNT1 ;
 242:L P[213] 12mm/sec CNT1 ;
 243:L P[214] 12mm/sec CNT1 ;
 244:L P[215] 12mm/sec CNT1 ;
 245:L P[216] 12mm/sec CNT1 ;
 246:L P[217] 12mm/sec CNT1 ;
 247:L P[218] 12mm/sec CNT1 ;
 248:L P[219] 12mm/sec CNT1 ;
 249:L P[220] 12mm/sec CNT1 ;
 250:L P[221] 12mm/sec CNT1 ;
 251:L P[222] 12mm/sec CNT1 ;
 252:L P[223] 12mm/sec CNT1 ;
 253:L P[224] 12mm/sec CNT1 ;
 254:L P[225] 12mm/sec CNT1 ;
 255:L P[226] 12mm/sec CNT1 ;
 256:L P[227] 12mm/sec CNT1 ;
 257:L P[228] 12mm/sec CNT1 ;
 258:L P[229] 12mm/sec CNT1 ;
 259:L P[230] 12mm/sec CNT1 ;
 260:L P[231] 12mm/sec CNT1 ;
 261:L P[232] 12mm/sec CNT1 ;
 262:L P[233] 12mm/sec CNT1 ;
 263:L P[234] 12mm/sec CNT1 ;
 264:L P[235] 12mm/sec CNT1 ;
 265:L P[236] 12mm/sec CNT1 ;
 266:L P[237] 12mm/sec CNT1 ;
 267:L P[238] 12mm/sec CNT1 ;
 268:L P[239] 12mm/sec CNT1 ;
 269:L P[240] 12mm/sec CNT1 ;
 270:L P[241] 12mm/sec CNT1 ;
 271:L P[242] 12mm/sec CNT1 ;
 272:L P[243] 12mm/sec CNT1 ;
 273:L P[244] 12mm/sec CNT1 ;
 274:L P[245] 12mm/sec CNT1 ;
 275:L P[246] 12mm/sec CNT1 ;
 276:L P[247] 12mm/sec CNT1 ;
 277:L P[248] 12mm/sec CNT1 ;
 278:L P[249] 12mm/sec CNT1 ;
 279:L P[250] 12mm/sec CNT1 ;
 280:L P[251] 12mm/sec CNT1 ;
 281:L P[252] 12mm/sec CNT1 ;
 282:L P[253] 12mm/sec CNT1 ;
 283:L P[254] 12mm/sec CNT1 ;
 284:L P[255] 12mm/sec CNT1 ;
 285:L P[256] 12mm/sec CNT1 ;
 286:L P[257] 12mm/sec CNT1 ;
 287:L P[258] 12mm/sec CNT1 ;
 288:L P[259] 12mm/sec CNT1 ;
 289:L P[260] 12mm/sec CNT1 ;
 290:L P[261] 12mm/sec CNT1 ;
 291:L P[262] 12mm/sec CNT1 ;
 292:L P[263] 12mm/sec CNT1 ;
 293:L P[264] 12mm/sec CNT1 ;
 294:L P[265] 12mm/sec CNT1 ;
 295:L P[266] 12mm/sec CNT1 ;
 296:L P[267] 12mm/sec CNT1 ;
 297:L P[268] 12mm/sec CNT1 ;
 298:L P[269] 12mm/sec CNT1 ;
 299:L P[270] 12mm/sec CNT1 ;
 300:L P[271] 12mm/sec CNT1 ;
 301:L P[272] 12mm/sec CNT1 ;
 302:L P[273] 12mm/sec CNT1 ;
 303:L P[274] 12mm/sec FINE ;
 304:  DO[1]=OFF ;
 305:L P[275] 100mm/sec FINE ;
 306:J P[279] 100% CNT50 ;
 307:J P[280] 100% FINE ;
/POS
P[1]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -176.946 mm,	Y = -150.000 mm,	Z = 74.392 mm,
	W = -170.5920 deg,	P = 3.4049 deg,	R = -109.7197 deg
};
P[2]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -170.000 mm,	Y = -150.000 mm,	Z = 35.000 mm,
	W = -170.5920 deg,	P = 3.4049 deg,	R = -109.7197 deg
};
P[3]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 170.000 mm,	Y = -150.000 mm,	Z = 35.000 mm,
	W = -170.5920 deg,	P = 3.4049 deg,	R = -109.7197 deg
};
P[4]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 172.941 mm,	Y = -149.856 mm,	Z = 35.000 mm,
	W = -170.9601 deg,	P = 4.2935 deg,	R = -109.5750 deg
};
P[5]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 175.853 mm,	Y = -149.424 mm,	Z = 35.000 mm,
	W = -171.4123 deg,	P = 5.1429 deg,	R = -109.4427 deg
};
P[6]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 177.289 mm,	Y = -149.101 mm,	Z = 35.000 mm,
	W = -171.6688 deg,	P = 5.5505 deg,	R = -109.3818 deg
};
P[7]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 180.107 mm,	Y = -148.246 mm,	Z = 35.000 mm,
	W = -172.2397 deg,	P = 6.3264 deg,	R = -109.2714 deg
};
P[8]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 182.827 mm,	Y = -147.120 mm,	Z = 35.000 mm,
	W = -172.8841 deg,	P = 7.0441 deg,	R = -109.1769 deg
};
P[9]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 184.142 mm,	Y = -146.458 mm,	Z = 35.000 mm,
	W = -173.2321 deg,	P = 7.3789 deg,	R = -109.1358 deg
};
P[10]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 186.667 mm,	Y = -144.944 mm,	Z = 35.000 mm,
	W = -173.9758 deg,	P = 7.9965 deg,	R = -109.0659 deg
};
P[11]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 189.032 mm,	Y = -143.190 mm,	Z = 35.000 mm,
	W = -174.7775 deg,	P = 8.5398 deg,	R = -109.0117 deg
};
P[12]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 191.213 mm,	Y = -141.213 mm,	Z = 35.000 mm,
	W = -175.6299 deg,	P = 9.0033 deg,	R = -108.9722 deg
};
P[13]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 192.229 mm,	Y = -140.147 mm,	Z = 35.000 mm,
	W = -176.0727 deg,	P = 9.2038 deg,	R = -108.9575 deg
};
P[14]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 194.096 mm,	Y = -137.871 mm,	Z = 35.000 mm,
	W = -176.9860 deg,	P = 9.5394 deg,	R = -108.9367 deg
};
P[15]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 195.732 mm,	Y = -135.423 mm,	Z = 35.000 mm,
	W = -177.9289 deg,	P = 9.7853 deg,	R = -108.9255 deg
};
P[16]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 197.120 mm,	Y = -132.827 mm,	Z = 35.000 mm,
	W = -178.8924 deg,	P = 9.9391 deg,	R = -108.9210 deg
};
P[17]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 197.716 mm,	Y = -131.481 mm,	Z = 35.000 mm,
	W = -179.3788 deg,	P = 9.9809 deg,	R = -108.9204 deg
};
P[18]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 198.708 mm,	Y = -128.709 mm,	Z = 35.000 mm,
	W = 179.6449 deg,	P = 9.9938 deg,	R = -108.9202 deg
};
P[19]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 199.424 mm,	Y = -125.853 mm,	Z = 35.000 mm,
	W = 178.6722 deg,	P = 9.9123 deg,	R = -108.9189 deg
};
P[20]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 199.856 mm,	Y = -122.941 mm,	Z = 35.000 mm,
	W = 177.7126 deg,	P = 9.7375 deg,	R = -108.9132 deg
};
P[21]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 200.000 mm,	Y = -120.000 mm,	Z = 35.000 mm,
	W = 176.7755 deg,	P = 9.4709 deg,	R = -108.9000 deg
};
P[22]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 200.000 mm,	Y = 120.000 mm,	Z = 35.000 mm,
	W = 176.7755 deg,	P = 9.4709 deg,	R = -108.9000 deg
};
P[23]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 199.964 mm,	Y = 121.472 mm,	Z = 35.000 mm,
	W = 176.3184 deg,	P = 9.3040 deg,	R = -108.8898 deg
};
P[24]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 199.675 mm,	Y = 124.402 mm,	Z = 35.000 mm,
	W = 175.4322 deg,	P = 8.9053 deg,	R = -108.8605 deg
};
P[25]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 199.424 mm,	Y = 125.853 mm,	Z = 35.000 mm,
	W = 175.0053 deg,	P = 8.6744 deg,	R = -108.8410 deg
};
P[26]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 198.708 mm,	Y = 128.709 mm,	Z = 35.000 mm,
	W = 174.1890 deg,	P = 8.1523 deg,	R = -108.7909 deg
};
P[27]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 198.246 mm,	Y = 130.107 mm,	Z = 35.000 mm,
	W = 173.8014 deg,	P = 7.8625 deg,	R = -108.7602 deg
};
P[28]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 197.120 mm,	Y = 132.827 mm,	Z = 35.000 mm,
	W = 173.0719 deg,	P = 7.2289 deg,	R = -108.6865 deg
};
P[29]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 196.458 mm,	Y = 134.142 mm,	Z = 35.000 mm,
	W = 172.7315 deg,	P = 6.8865 deg,	R = -108.6435 deg
};
P[30]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 194.944 mm,	Y = 136.667 mm,	Z = 35.000 mm,
	W = 172.1034 deg,	P = 6.1550 deg,	R = -108.5454 deg
};
P[31]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 193.190 mm,	Y = 139.032 mm,	Z = 35.000 mm,
	W = 171.5498 deg,	P = 5.3668 deg,	R = -108.4315 deg
};
P[32]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 191.213 mm,	Y = 141.213 mm,	Z = 35.000 mm,
	W = 171.0753 deg,	P = 4.5295 deg,	R = -108.3029 deg
};
P[33]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 189.032 mm,	Y = 143.190 mm,	Z = 35.000 mm,
	W = 170.6839 deg,	P = 3.6507 deg,	R = -108.1614 deg
};
P[34]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 187.871 mm,	Y = 144.096 mm,	Z = 35.000 mm,
	W = 170.5203 deg,	P = 3.1984 deg,	R = -108.0863 deg
};
P[35]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 185.423 mm,	Y = 145.732 mm,	Z = 35.000 mm,
	W = 170.2592 deg,	P = 2.2728 deg,	R = -107.9293 deg
};
P[36]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 182.827 mm,	Y = 147.120 mm,	Z = 35.000 mm,
	W = 170.0875 deg,	P = 1.3267 deg,	R = -107.7652 deg
};
P[37]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 180.107 mm,	Y = 148.246 mm,	Z = 35.000 mm,
	W = 170.0067 deg,	P = 0.3685 deg,	R = -107.5970 deg
};
P[38]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 177.289 mm,	Y = 149.101 mm,	Z = 35.000 mm,
	W = 170.0174 deg,	P = -0.5930 deg,	R = -107.4275 deg
};
P[39]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 174.402 mm,	Y = 149.675 mm,	Z = 35.000 mm,
	W = 170.1195 deg,	P = -1.5491 deg,	R = -107.2599 deg
};
P[40]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 172.941 mm,	Y = 149.856 mm,	Z = 35.000 mm,
	W = 170.2046 deg,	P = -2.0225 deg,	R = -107.1778 deg
};
P[41]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 170.000 mm,	Y = 150.000 mm,	Z = 35.000 mm,
	W = 170.4421 deg,	P = -2.9543 deg,	R = -107.0186 deg
};
P[42]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -170.000 mm,	Y = 150.000 mm,	Z = 35.000 mm,
	W = 170.4421 deg,	P = -2.9543 deg,	R = -107.0186 deg
};
P[43]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -172.941 mm,	Y = 149.856 mm,	Z = 35.000 mm,
	W = 170.7677 deg,	P = -3.8593 deg,	R = -106.8685 deg
};
P[44]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -175.853 mm,	Y = 149.424 mm,	Z = 35.000 mm,
	W = 171.1788 deg,	P = -4.7291 deg,	R = -106.7298 deg
};
P[45]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -177.289 mm,	Y = 149.101 mm,	Z = 35.000 mm,
	W = 171.4155 deg,	P = -5.1482 deg,	R = -106.6654 deg
};
P[46]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -180.107 mm,	Y = 148.246 mm,	Z = 35.000 mm,
	W = 171.9484 deg,	P = -5.9503 deg,	R = -106.5474 deg
};
P[47]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -182.827 mm,	Y = 147.120 mm,	Z = 35.000 mm,
	W = 172.5572 deg,	P = -6.6976 deg,	R = -106.4450 deg
};
P[48]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -185.423 mm,	Y = 145.732 mm,	Z = 35.000 mm,
	W = 173.2366 deg,	P = -7.3831 deg,	R = -106.3588 deg
};
P[49]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -187.871 mm,	Y = 144.096 mm,	Z = 35.000 mm,
	W = 173.9807 deg,	P = -8.0003 deg,	R = -106.2889 deg
};
P[50]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -190.147 mm,	Y = 142.229 mm,	Z = 35.000 mm,
	W = 174.7828 deg,	P = -8.5430 deg,	R = -106.2349 deg
};
P[51]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -192.229 mm,	Y = 140.147 mm,	Z = 35.000 mm,
	W = 175.6355 deg,	P = -9.0060 deg,	R = -106.1955 deg
};
P[52]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -194.096 mm,	Y = 137.871 mm,	Z = 35.000 mm,
	W = 176.5309 deg,	P = -9.3847 deg,	R = -106.1691 deg
};
P[53]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -195.732 mm,	Y = 135.423 mm,	Z = 35.000 mm,
	W = 177.4603 deg,	P = -9.6753 deg,	R = -106.1535 deg
};
P[54]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -197.120 mm,	Y = 132.827 mm,	Z = 35.000 mm,
	W = 178.4148 deg,	P = -9.8748 deg,	R = -106.1461 deg
};
P[55]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -198.246 mm,	Y = 130.107 mm,	Z = 35.000 mm,
	W = 179.3850 deg,	P = -9.9813 deg,	R = -106.1439 deg
};
P[56]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -199.101 mm,	Y = 127.289 mm,	Z = 35.000 mm,
	W = -179.6387 deg,	P = -9.9935 deg,	R = -106.1437 deg
};
P[57]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -199.675 mm,	Y = 124.402 mm,	Z = 35.000 mm,
	W = -178.6660 deg,	P = -9.9115 deg,	R = -106.1423 deg
};
P[58]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -199.964 mm,	Y = 121.472 mm,	Z = 35.000 mm,
	W = -177.7065 deg,	P = -9.7360 deg,	R = -106.1366 deg
};
P[59]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -200.000 mm,	Y = 120.000 mm,	Z = 35.000 mm,
	W = -177.2347 deg,	P = -9.6138 deg,	R = -106.1311 deg
};
P[60]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -200.000 mm,	Y = -120.000 mm,	Z = 35.000 mm,
	W = -177.2347 deg,	P = -9.6138 deg,	R = -106.1311 deg
};
P[61]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -199.856 mm,	Y = -122.941 mm,	Z = 35.000 mm,
	W = -176.3126 deg,	P = -9.3018 deg,	R = -106.1131 deg
};
P[62]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -199.424 mm,	Y = -125.853 mm,	Z = 35.000 mm,
	W = -175.4267 deg,	P = -8.9024 deg,	R = -106.0838 deg
};
P[63]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -198.708 mm,	Y = -128.709 mm,	Z = 35.000 mm,
	W = -174.5854 deg,	P = -8.4198 deg,	R = -106.0410 deg
};
P[64]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -197.716 mm,	Y = -131.481 mm,	Z = 35.000 mm,
	W = -173.7966 deg,	P = -7.8587 deg,	R = -105.9832 deg
};
P[65]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -196.458 mm,	Y = -134.142 mm,	Z = 35.000 mm,
	W = -173.0674 deg,	P = -7.2246 deg,	R = -105.9094 deg
};
P[66]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -194.944 mm,	Y = -136.667 mm,	Z = 35.000 mm,
	W = -172.4044 deg,	P = -6.5236 deg,	R = -105.8193 deg
};
P[67]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -193.190 mm,	Y = -139.032 mm,	Z = 35.000 mm,
	W = -171.8134 deg,	P = -5.7625 deg,	R = -105.7131 deg
};
P[68]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -191.213 mm,	Y = -141.213 mm,	Z = 35.000 mm,
	W = -171.2993 deg,	P = -4.9484 deg,	R = -105.5916 deg
};
P[69]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -190.147 mm,	Y = -142.229 mm,	Z = 35.000 mm,
	W = -171.0725 deg,	P = -4.5240 deg,	R = -105.5255 deg
};
P[70]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -189.032 mm,	Y = -143.190 mm,	Z = 35.000 mm,
	W = -170.8665 deg,	P = -4.0891 deg,	R = -105.4562 deg
};
P[71]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -186.667 mm,	Y = -144.944 mm,	Z = 35.000 mm,
	W = -170.5184 deg,	P = -3.1925 deg,	R = -105.3088 deg
};
P[72]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -184.142 mm,	Y = -146.458 mm,	Z = 35.000 mm,
	W = -170.2578 deg,	P = -2.2668 deg,	R = -105.1518 deg
};
P[73]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -181.481 mm,	Y = -147.716 mm,	Z = 35.000 mm,
	W = -170.0867 deg,	P = -1.3206 deg,	R = -104.9877 deg
};
P[74]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -178.709 mm,	Y = -148.708 mm,	Z = 35.000 mm,
	W = -170.0065 deg,	P = -0.3624 deg,	R = -104.8194 deg
};
P[75]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -175.853 mm,	Y = -149.424 mm,	Z = 35.000 mm,
	W = -170.0178 deg,	P = 0.5991 deg,	R = -104.6499 deg
};
P[76]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -172.941 mm,	Y = -149.856 mm,	Z = 35.000 mm,
	W = -170.1205 deg,	P = 1.5552 deg,	R = -104.4824 deg
};
P[77]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -170.000 mm,	Y = -150.000 mm,	Z = 35.000 mm,
	W = -170.3137 deg,	P = 2.4972 deg,	R = -104.3197 deg
};
P[78]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -176.946 mm,	Y = -150.000 mm,	Z = 74.392 mm,
	W = -170.3137 deg,	P = 2.4972 deg,	R = -104.3197 deg
};
P[79]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -150.859 mm,	Y = -46.893 mm,	Z = 46.392 mm,
	W = -170.1489 deg,	P = 1.7279 deg,	R = -16.9550 deg
};
P[80]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -150.000 mm,	Y = -40.000 mm,	Z = 7.000 mm,
	W = -170.1489 deg,	P = 1.7279 deg,	R = -16.9550 deg
};
P[81]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -148.476 mm,	Y = -28.372 mm,	Z = 7.000 mm,
	W = -170.1279 deg,	P = 1.6021 deg,	R = -16.9769 deg
};
P[82]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -146.754 mm,	Y = -16.563 mm,	Z = 7.000 mm,
	W = -170.1038 deg,	P = 1.4444 deg,	R = -17.0043 deg
};
P[83]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -144.984 mm,	Y = -5.753 mm,	Z = 7.000 mm,
	W = -170.0792 deg,	P = 1.2626 deg,	R = -17.0361 deg
};
P[84]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -143.335 mm,	Y = 3.236 mm,	Z = 7.000 mm,
	W = -170.0570 deg,	P = 1.0719 deg,	R = -17.0695 deg
};
P[85]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -141.649 mm,	Y = 11.449 mm,	Z = 7.000 mm,
	W = -170.0360 deg,	P = 0.8516 deg,	R = -17.1082 deg
};
P[86]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -139.926 mm,	Y = 18.913 mm,	Z = 7.000 mm,
	W = -170.0175 deg,	P = 0.5951 deg,	R = -17.1533 deg
};
P[87]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -138.169 mm,	Y = 25.650 mm,	Z = 7.000 mm,
	W = -170.0043 deg,	P = 0.2941 deg,	R = -17.2063 deg
};
P[88]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -136.016 mm,	Y = 32.810 mm,	Z = 7.000 mm,
	W = -170.0010 deg,	P = -0.1414 deg,	R = -17.2831 deg
};
P[89]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -134.185 mm,	Y = 38.034 mm,	Z = 7.000 mm,
	W = -170.0169 deg,	P = -0.5833 deg,	R = -17.3609 deg
};
P[90]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -132.322 mm,	Y = 42.608 mm,	Z = 7.000 mm,
	W = -170.0619 deg,	P = -1.1170 deg,	R = -17.4547 deg
};
P[91]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -130.046 mm,	Y = 47.275 mm,	Z = 7.000 mm,
	W = -170.1827 deg,	P = -1.9121 deg,	R = -17.5933 deg
};
P[92]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -129.278 mm,	Y = 48.638 mm,	Z = 7.000 mm,
	W = -170.2476 deg,	P = -2.2223 deg,	R = -17.6468 deg
};
P[93]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -127.727 mm,	Y = 51.083 mm,	Z = 7.000 mm,
	W = -170.4321 deg,	P = -2.9214 deg,	R = -17.7660 deg
};
P[94]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -126.945 mm,	Y = 52.169 mm,	Z = 7.000 mm,
	W = -170.5596 deg,	P = -3.3134 deg,	R = -17.8317 deg
};
P[95]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -125.368 mm,	Y = 54.074 mm,	Z = 7.000 mm,
	W = -170.9106 deg,	P = -4.1869 deg,	R = -17.9746 deg
};
P[96]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -124.572 mm,	Y = 54.897 mm,	Z = 7.000 mm,
	W = -171.1462 deg,	P = -4.6674 deg,	R = -18.0507 deg
};
P[97]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -122.969 mm,	Y = 56.290 mm,	Z = 7.000 mm,
	W = -171.7716 deg,	P = -5.7025 deg,	R = -18.2071 deg
};
P[98]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -121.348 mm,	Y = 57.357 mm,	Z = 7.000 mm,
	W = -172.6440 deg,	P = -6.7929 deg,	R = -18.3576 deg
};
P[99]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -119.712 mm,	Y = 58.111 mm,	Z = 7.000 mm,
	W = -173.7879 deg,	P = -7.8519 deg,	R = -18.4851 deg
};
P[100]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -118.059 mm,	Y = 58.563 mm,	Z = 7.000 mm,
	W = -175.1713 deg,	P = -8.7673 deg,	R = -18.5752 deg
};
P[101]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -116.392 mm,	Y = 58.725 mm,	Z = 7.000 mm,
	W = -176.6951 deg,	P = -9.4433 deg,	R = -18.6245 deg
};
P[102]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -114.710 mm,	Y = 58.611 mm,	Z = 7.000 mm,
	W = -178.2236 deg,	P = -9.8425 deg,	R = -18.6431 deg
};
P[103]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -113.014 mm,	Y = 58.233 mm,	Z = 7.000 mm,
	W = -179.6381 deg,	P = -9.9935 deg,	R = -18.6463 deg
};
P[104]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -111.304 mm,	Y = 57.603 mm,	Z = 7.000 mm,
	W = 179.1288 deg,	P = -9.9624 deg,	R = -18.6467 deg
};
P[105]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -109.581 mm,	Y = 56.732 mm,	Z = 7.000 mm,
	W = 178.0945 deg,	P = -9.8186 deg,	R = -18.6504 deg
};
P[106]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -107.845 mm,	Y = 55.635 mm,	Z = 7.000 mm,
	W = 177.2451 deg,	P = -9.6167 deg,	R = -18.6588 deg
};
P[107]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -105.219 mm,	Y = 53.589 mm,	Z = 7.000 mm,
	W = 176.2584 deg,	P = -9.2802 deg,	R = -18.6784 deg
};
P[108]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -103.455 mm,	Y = 51.976 mm,	Z = 7.000 mm,
	W = 175.7516 deg,	P = -9.0610 deg,	R = -18.6939 deg
};
P[109]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -100.787 mm,	Y = 49.216 mm,	Z = 7.000 mm,
	W = 175.1600 deg,	P = -8.7611 deg,	R = -18.7181 deg
};
P[110]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -98.097 mm,	Y = 46.083 mm,	Z = 7.000 mm,
	W = 174.7190 deg,	P = -8.5039 deg,	R = -18.7411 deg
};
P[111]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -95.386 mm,	Y = 42.619 mm,	Z = 7.000 mm,
	W = 174.3873 deg,	P = -8.2897 deg,	R = -18.7618 deg
};
P[112]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -92.656 mm,	Y = 38.865 mm,	Z = 7.000 mm,
	W = 174.1370 deg,	P = -8.1151 deg,	R = -18.7795 deg
};
P[113]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -89.908 mm,	Y = 34.863 mm,	Z = 7.000 mm,
	W = 173.9488 deg,	P = -7.9762 deg,	R = -18.7941 deg
};
P[114]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -84.367 mm,	Y = 26.281 mm,	Z = 7.000 mm,
	W = 173.7113 deg,	P = -7.7908 deg,	R = -18.8144 deg
};
P[115]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -77.841 mm,	Y = 15.669 mm,	Z = 7.000 mm,
	W = 173.6094 deg,	P = -7.7076 deg,	R = -18.8237 deg
};
P[116]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -70.330 mm,	Y = 3.397 mm,	Z = 7.000 mm,
	W = 173.6869 deg,	P = -7.7711 deg,	R = -18.8166 deg
};
P[117]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -65.619 mm,	Y = -4.016 mm,	Z = 7.000 mm,
	W = 173.8486 deg,	P = -7.8994 deg,	R = -18.8024 deg
};
P[118]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -62.792 mm,	Y = -8.270 mm,	Z = 7.000 mm,
	W = 173.9975 deg,	P = -8.0128 deg,	R = -18.7902 deg
};
P[119]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -59.965 mm,	Y = -12.329 mm,	Z = 7.000 mm,
	W = 174.1951 deg,	P = -8.1567 deg,	R = -18.7752 deg
};
P[120]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -57.141 mm,	Y = -16.150 mm,	Z = 7.000 mm,
	W = 174.4536 deg,	P = -8.3340 deg,	R = -18.7574 deg
};
P[121]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -55.260 mm,	Y = -18.545 mm,	Z = 7.000 mm,
	W = 174.6683 deg,	P = -8.4723 deg,	R = -18.7441 deg
};
P[122]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -52.444 mm,	Y = -21.878 mm,	Z = 7.000 mm,
	W = 175.0712 deg,	P = -8.7118 deg,	R = -18.7223 deg
};
P[123]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -49.635 mm,	Y = -24.862 mm,	Z = 7.000 mm,
	W = 175.6008 deg,	P = -8.9892 deg,	R = -18.6994 deg
};
P[124]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -46.835 mm,	Y = -27.456 mm,	Z = 7.000 mm,
	W = 176.3023 deg,	P = -9.2977 deg,	R = -18.6772 deg
};
P[125]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -44.046 mm,	Y = -29.618 mm,	Z = 7.000 mm,
	W = 177.2370 deg,	P = -9.6145 deg,	R = -18.6590 deg
};
P[126]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -42.194 mm,	Y = -30.800 mm,	Z = 7.000 mm,
	W = 178.0206 deg,	P = -9.8041 deg,	R = -18.6509 deg
};
P[127]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -39.425 mm,	Y = -32.172 mm,	Z = 7.000 mm,
	W = 179.3515 deg,	P = -9.9792 deg,	R = -18.6465 deg
};
P[128]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -37.587 mm,	Y = -32.829 mm,	Z = 7.000 mm,
	W = -179.6931 deg,	P = -9.9953 deg,	R = -18.6463 deg
};
P[129]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -35.753 mm,	Y = -33.288 mm,	Z = 7.000 mm,
	W = -178.7123 deg,	P = -9.9176 deg,	R = -18.6451 deg
};
P[130]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -33.925 mm,	Y = -33.557 mm,	Z = 7.000 mm,
	W = -177.7365 deg,	P = -9.7430 deg,	R = -18.6395 deg
};
P[131]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -32.101 mm,	Y = -33.642 mm,	Z = 7.000 mm,
	W = -176.7964 deg,	P = -9.4779 deg,	R = -18.6265 deg
};
P[132]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -30.282 mm,	Y = -33.550 mm,	Z = 7.000 mm,
	W = -175.9185 deg,	P = -9.1369 deg,	R = -18.6044 deg
};
P[133]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -28.467 mm,	Y = -33.288 mm,	Z = 7.000 mm,
	W = -175.1214 deg,	P = -8.7398 deg,	R = -18.5728 deg
};
P[134]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -26.656 mm,	Y = -32.864 mm,	Z = 7.000 mm,
	W = -174.4149 deg,	P = -8.3082 deg,	R = -18.5328 deg
};
P[135]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -24.849 mm,	Y = -32.283 mm,	Z = 7.000 mm,
	W = -173.8006 deg,	P = -7.8619 deg,	R = -18.4862 deg
};
P[136]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -23.046 mm,	Y = -31.554 mm,	Z = 7.000 mm,
	W = -173.2744 deg,	P = -7.4175 deg,	R = -18.4354 deg
};
P[137]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -21.246 mm,	Y = -30.684 mm,	Z = 7.000 mm,
	W = -172.8282 deg,	P = -6.9872 deg,	R = -18.3825 deg
};
P[138]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -19.450 mm,	Y = -29.678 mm,	Z = 7.000 mm,
	W = -172.4526 deg,	P = -6.5793 deg,	R = -18.3294 deg
};
P[139]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -16.761 mm,	Y = -27.932 mm,	Z = 7.000 mm,
	W = -172.0000 deg,	P = -6.0196 deg,	R = -18.2525 deg
};
P[140]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -13.185 mm,	Y = -25.198 mm,	Z = 7.000 mm,
	W = -171.5575 deg,	P = -5.3790 deg,	R = -18.1594 deg
};
P[141]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -10.509 mm,	Y = -22.873 mm,	Z = 7.000 mm,
	W = -171.3151 deg,	P = -4.9762 deg,	R = -18.0985 deg
};
P[142]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -6.949 mm,	Y = -19.451 mm,	Z = 7.000 mm,
	W = -171.0775 deg,	P = -4.5337 deg,	R = -18.0297 deg
};
P[143]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -4.282 mm,	Y = -16.676 mm,	Z = 7.000 mm,
	W = -170.9470 deg,	P = -4.2655 deg,	R = -17.9872 deg
};
P[144]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = -0.731 mm,	Y = -12.739 mm,	Z = 7.000 mm,
	W = -170.8199 deg,	P = -3.9827 deg,	R = -17.9417 deg
};
P[145]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 4.590 mm,	Y = -6.444 mm,	Z = 7.000 mm,
	W = -170.7024 deg,	P = -3.6979 deg,	R = -17.8952 deg
};
P[146]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 11.684 mm,	Y = 2.384 mm,	Z = 7.000 mm,
	W = -170.6426 deg,	P = -3.5427 deg,	R = -17.8697 deg
};
P[147]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 18.789 mm,	Y = 11.300 mm,	Z = 7.000 mm,
	W = -170.6732 deg,	P = -3.6231 deg,	R = -17.8829 deg
};
P[148]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 24.134 mm,	Y = 17.774 mm,	Z = 7.000 mm,
	W = -170.7610 deg,	P = -3.8431 deg,	R = -17.9190 deg
};
P[149]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 29.499 mm,	Y = 23.857 mm,	Z = 7.000 mm,
	W = -170.9255 deg,	P = -4.2193 deg,	R = -17.9798 deg
};
P[150]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 32.190 mm,	Y = 26.692 mm,	Z = 7.000 mm,
	W = -171.0480 deg,	P = -4.4749 deg,	R = -18.0204 deg
};
P[151]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 34.889 mm,	Y = 29.359 mm,	Z = 7.000 mm,
	W = -171.2072 deg,	P = -4.7819 deg,	R = -18.0685 deg
};
P[152]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 37.596 mm,	Y = 31.833 mm,	Z = 7.000 mm,
	W = -171.4138 deg,	P = -5.1454 deg,	R = -18.1243 deg
};
P[153]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 40.311 mm,	Y = 34.092 mm,	Z = 7.000 mm,
	W = -171.6820 deg,	P = -5.5705 deg,	R = -18.1878 deg
};
P[154]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 43.036 mm,	Y = 36.111 mm,	Z = 7.000 mm,
	W = -172.0309 deg,	P = -6.0605 deg,	R = -18.2583 deg
};
P[155]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 45.770 mm,	Y = 37.866 mm,	Z = 7.000 mm,
	W = -172.4842 deg,	P = -6.6155 deg,	R = -18.3342 deg
};
P[156]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 48.516 mm,	Y = 39.335 mm,	Z = 7.000 mm,
	W = -173.0707 deg,	P = -7.2277 deg,	R = -18.4125 deg
};
P[157]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 50.352 mm,	Y = 40.144 mm,	Z = 7.000 mm,
	W = -173.5508 deg,	P = -7.6587 deg,	R = -18.4635 deg
};
P[158]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 52.194 mm,	Y = 40.807 mm,	Z = 7.000 mm,
	W = -174.1119 deg,	P = -8.0970 deg,	R = -18.5114 deg
};
P[159]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 54.042 mm,	Y = 41.319 mm,	Z = 7.000 mm,
	W = -174.7596 deg,	P = -8.5289 deg,	R = -18.5539 deg
};
P[160]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 55.895 mm,	Y = 41.672 mm,	Z = 7.000 mm,
	W = -175.4951 deg,	P = -8.9370 deg,	R = -18.5892 deg
};
P[161]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 57.754 mm,	Y = 41.859 mm,	Z = 7.000 mm,
	W = -176.3129 deg,	P = -9.3019 deg,	R = -18.6158 deg
};
P[162]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 59.620 mm,	Y = 41.872 mm,	Z = 7.000 mm,
	W = -177.2000 deg,	P = -9.6038 deg,	R = -18.6332 deg
};
P[163]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 61.492 mm,	Y = 41.706 mm,	Z = 7.000 mm,
	W = -178.1352 deg,	P = -9.8263 deg,	R = -18.6425 deg
};
P[164]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 63.370 mm,	Y = 41.354 mm,	Z = 7.000 mm,
	W = -179.0918 deg,	P = -9.9591 deg,	R = -18.6459 deg
};
P[165]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 65.256 mm,	Y = 40.807 mm,	Z = 7.000 mm,
	W = 179.9592 deg,	P = -9.9999 deg,	R = -18.6463 deg
};
P[166]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 68.097 mm,	Y = 39.608 mm,	Z = 7.000 mm,
	W = 178.6073 deg,	P = -9.9035 deg,	R = -18.6479 deg
};
P[167]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 70.000 mm,	Y = 38.546 mm,	Z = 7.000 mm,
	W = 177.7823 deg,	P = -9.7534 deg,	R = -18.6528 deg
};
P[168]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 71.911 mm,	Y = 37.266 mm,	Z = 7.000 mm,
	W = 177.0316 deg,	P = -9.5535 deg,	R = -18.6621 deg
};
P[169]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 74.792 mm,	Y = 34.926 mm,	Z = 7.000 mm,
	W = 176.0887 deg,	P = -9.2105 deg,	R = -18.6831 deg
};
P[170]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 76.722 mm,	Y = 33.102 mm,	Z = 7.000 mm,
	W = 175.6152 deg,	P = -8.9962 deg,	R = -18.6989 deg
};
P[171]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 79.628 mm,	Y = 30.020 mm,	Z = 7.000 mm,
	W = 175.0801 deg,	P = -8.7167 deg,	R = -18.7219 deg
};
P[172]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 81.573 mm,	Y = 27.763 mm,	Z = 7.000 mm,
	W = 174.8125 deg,	P = -8.5610 deg,	R = -18.7358 deg
};
P[173]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 84.498 mm,	Y = 24.123 mm,	Z = 7.000 mm,
	W = 174.5116 deg,	P = -8.3721 deg,	R = -18.7537 deg
};
P[174]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 88.411 mm,	Y = 18.899 mm,	Z = 7.000 mm,
	W = 174.2532 deg,	P = -8.1976 deg,	R = -18.7710 deg
};
P[175]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 93.313 mm,	Y = 11.995 mm,	Z = 7.000 mm,
	W = 174.1035 deg,	P = -8.0909 deg,	R = -18.7820 deg
};
P[176]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 99.198 mm,	Y = 3.568 mm,	Z = 7.000 mm,
	W = 174.1361 deg,	P = -8.1145 deg,	R = -18.7796 deg
};
P[177]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 103.115 mm,	Y = -1.890 mm,	Z = 7.000 mm,
	W = 174.2903 deg,	P = -8.2233 deg,	R = -18.7684 deg
};
P[178]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 107.018 mm,	Y = -7.037 mm,	Z = 7.000 mm,
	W = 174.5761 deg,	P = -8.4139 deg,	R = -18.7496 deg
};
P[179]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 110.904 mm,	Y = -11.713 mm,	Z = 7.000 mm,
	W = 175.0431 deg,	P = -8.6959 deg,	R = -18.7237 deg
};
P[180]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 112.838 mm,	Y = -13.826 mm,	Z = 7.000 mm,
	W = 175.3708 deg,	P = -8.8737 deg,	R = -18.7086 deg
};
P[181]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 114.765 mm,	Y = -15.763 mm,	Z = 7.000 mm,
	W = 175.7829 deg,	P = -9.0755 deg,	R = -18.6928 deg
};
P[182]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 116.685 mm,	Y = -17.503 mm,	Z = 7.000 mm,
	W = 176.3020 deg,	P = -9.2976 deg,	R = -18.6772 deg
};
P[183]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 118.597 mm,	Y = -19.027 mm,	Z = 7.000 mm,
	W = 176.9575 deg,	P = -9.5304 deg,	R = -18.6633 deg
};
P[184]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 120.501 mm,	Y = -20.316 mm,	Z = 7.000 mm,
	W = 177.7848 deg,	P = -9.7540 deg,	R = -18.6528 deg
};
P[185]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 122.394 mm,	Y = -21.349 mm,	Z = 7.000 mm,
	W = 178.8214 deg,	P = -9.9310 deg,	R = -18.6473 deg
};
P[186]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 123.337 mm,	Y = -21.763 mm,	Z = 7.000 mm,
	W = 179.4278 deg,	P = -9.9838 deg,	R = -18.6465 deg
};
P[187]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 125.215 mm,	Y = -22.376 mm,	Z = 7.000 mm,
	W = -179.1797 deg,	P = -9.9666 deg,	R = -18.6460 deg
};
P[188]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 127.082 mm,	Y = -22.685 mm,	Z = 7.000 mm,
	W = -177.5846 deg,	P = -9.7068 deg,	R = -18.6380 deg
};
P[189]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 128.937 mm,	Y = -22.669 mm,	Z = 7.000 mm,
	W = -175.9004 deg,	P = -9.1288 deg,	R = -18.6038 deg
};
P[190]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 130.779 mm,	Y = -22.309 mm,	Z = 7.000 mm,
	W = -174.3007 deg,	P = -8.2305 deg,	R = -18.5251 deg
};
P[191]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 132.608 mm,	Y = -21.585 mm,	Z = 7.000 mm,
	W = -172.9469 deg,	P = -7.1070 deg,	R = -18.3976 deg
};
P[192]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 134.422 mm,	Y = -20.477 mm,	Z = 7.000 mm,
	W = -171.9154 deg,	P = -5.9052 deg,	R = -18.2363 deg
};
P[193]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 135.324 mm,	Y = -19.774 mm,	Z = 7.000 mm,
	W = -171.5183 deg,	P = -5.3168 deg,	R = -18.1501 deg
};
P[194]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 137.116 mm,	Y = -18.054 mm,	Z = 7.000 mm,
	W = -170.9253 deg,	P = -4.2190 deg,	R = -17.9798 deg
};
P[195]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 138.006 mm,	Y = -17.033 mm,	Z = 7.000 mm,
	W = -170.7113 deg,	P = -3.7204 deg,	R = -17.8990 deg
};
P[196]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 139.774 mm,	Y = -14.657 mm,	Z = 7.000 mm,
	W = -170.4056 deg,	P = -2.8323 deg,	R = -17.7509 deg
};
P[197]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 141.525 mm,	Y = -11.818 mm,	Z = 7.000 mm,
	W = -170.2171 deg,	P = -2.0825 deg,	R = -17.6227 deg
};
P[198]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 143.258 mm,	Y = -8.498 mm,	Z = 7.000 mm,
	W = -170.1052 deg,	P = -1.4539 deg,	R = -17.5136 deg
};
P[199]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 144.118 mm,	Y = -6.650 mm,	Z = 7.000 mm,
	W = -170.0690 deg,	P = -1.1789 deg,	R = -17.4655 deg
};
P[200]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 145.823 mm,	Y = -2.570 mm,	Z = 7.000 mm,
	W = -170.0240 deg,	P = -0.6955 deg,	R = -17.3807 deg
};
P[201]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 147.089 mm,	Y = 0.839 mm,	Z = 7.000 mm,
	W = -170.0073 deg,	P = -0.3832 deg,	R = -17.3257 deg
};
P[202]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 148.760 mm,	Y = 5.862 mm,	Z = 7.000 mm,
	W = -170.0000 deg,	P = -0.0222 deg,	R = -17.2621 deg
};
P[203]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 150.000 mm,	Y = 10.000 mm,	Z = 7.000 mm,
	W = -170.0023 deg,	P = 0.2135 deg,	R = -17.2205 deg
};
P[204]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 1',
	X = 148.084 mm,	Y = 3.323 mm,	Z = 46.392 mm,
	W = -170.0023 deg,	P = 0.2135 deg,	R = -17.2205 deg
};
P[205]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 170.000 mm,	Y = -106.716 mm,	Z = 38.284 mm,
	W = 135.0000 deg,	P = 0.0000 deg,	R = 0.0000 deg
};
P[206]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 170.000 mm,	Y = -135.000 mm,	Z = 10.000 mm,
	W = 135.0000 deg,	P = 0.0000 deg,	R = 0.0000 deg
};
P[207]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 171.470 mm,	Y = -134.928 mm,	Z = 10.000 mm,
	W = 135.0691 deg,	P = -2.8115 deg,	R = 2.8101 deg
};
P[208]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 172.926 mm,	Y = -134.712 mm,	Z = 10.000 mm,
	W = 135.2770 deg,	P = -5.6162 deg,	R = 5.6066 deg
};
P[209]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 174.354 mm,	Y = -134.354 mm,	Z = 10.000 mm,
	W = 135.6258 deg,	P = -8.4071 deg,	R = 8.3759 deg
};
P[210]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 175.740 mm,	Y = -133.858 mm,	Z = 10.000 mm,
	W = 136.1188 deg,	P = -11.1772 deg,	R = 11.1038 deg
};
P[211]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 177.071 mm,	Y = -133.229 mm,	Z = 10.000 mm,
	W = 136.7606 deg,	P = -13.9189 deg,	R = 13.7761 deg
};
P[212]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 178.334 mm,	Y = -132.472 mm,	Z = 10.000 mm,
	W = 137.5572 deg,	P = -16.6242 deg,	R = 16.3780 deg
};
P[213]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 179.516 mm,	Y = -131.595 mm,	Z = 10.000 mm,
	W = 138.5160 deg,	P = -19.2846 deg,	R = 18.8942 deg
};
P[214]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 180.607 mm,	Y = -130.607 mm,	Z = 10.000 mm,
	W = 139.6455 deg,	P = -21.8907 deg,	R = 21.3087 deg
};
P[215]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 181.595 mm,	Y = -129.516 mm,	Z = 10.000 mm,
	W = 140.9553 deg,	P = -24.4322 deg,	R = 23.6052 deg
};
P[216]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 182.472 mm,	Y = -128.334 mm,	Z = 10.000 mm,
	W = 142.4561 deg,	P = -26.8980 deg,	R = 25.7669 deg
};
P[217]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 183.229 mm,	Y = -127.071 mm,	Z = 10.000 mm,
	W = 144.1589 deg,	P = -29.2756 deg,	R = 27.7767 deg
};
P[218]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 183.858 mm,	Y = -125.740 mm,	Z = 10.000 mm,
	W = 146.0752 deg,	P = -31.5514 deg,	R = 29.6182 deg
};
P[219]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 184.354 mm,	Y = -124.354 mm,	Z = 10.000 mm,
	W = 148.2156 deg,	P = -33.7103 deg,	R = 31.2755 deg
};
P[220]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 184.712 mm,	Y = -122.926 mm,	Z = 10.000 mm,
	W = 150.5895 deg,	P = -35.7359 deg,	R = 32.7348 deg
};
P[221]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 184.928 mm,	Y = -121.470 mm,	Z = 10.000 mm,
	W = 153.2036 deg,	P = -37.6107 deg,	R = 33.9850 deg
};
P[222]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 185.000 mm,	Y = -120.000 mm,	Z = 10.000 mm,
	W = 156.0601 deg,	P = -39.3160 deg,	R = 35.0196 deg
};
P[223]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 185.000 mm,	Y = 120.000 mm,	Z = 10.000 mm,
	W = 156.0601 deg,	P = -39.3160 deg,	R = 35.0196 deg
};
P[224]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 184.856 mm,	Y = 121.956 mm,	Z = 10.000 mm,
	W = 160.2393 deg,	P = -41.2924 deg,	R = 36.0637 deg
};
P[225]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 184.712 mm,	Y = 122.926 mm,	Z = 10.000 mm,
	W = 162.4798 deg,	P = -42.1403 deg,	R = 36.4473 deg
};
P[226]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 184.354 mm,	Y = 124.354 mm,	Z = 10.000 mm,
	W = 166.0120 deg,	P = -43.2212 deg,	R = 36.8641 deg
};
P[227]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 183.858 mm,	Y = 125.740 mm,	Z = 10.000 mm,
	W = 169.7225 deg,	P = -44.0579 deg,	R = 37.1147 deg
};
P[228]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 183.229 mm,	Y = 127.071 mm,	Z = 10.000 mm,
	W = 173.5716 deg,	P = -44.6363 deg,	R = 37.2355 deg
};
P[229]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 182.472 mm,	Y = 128.334 mm,	Z = 10.000 mm,
	W = 177.5107 deg,	P = -44.9459 deg,	R = 37.2715 deg
};
P[230]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 181.595 mm,	Y = 129.516 mm,	Z = 10.000 mm,
	W = -178.5145 deg,	P = -44.9807 deg,	R = 37.2739 deg
};
P[231]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 180.607 mm,	Y = 130.607 mm,	Z = 10.000 mm,
	W = -174.5610 deg,	P = -44.7403 deg,	R = 37.2964 deg
};
P[232]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 179.516 mm,	Y = 131.595 mm,	Z = 10.000 mm,
	W = -170.6843 deg,	P = -44.2290 deg,	R = 37.3912 deg
};
P[233]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 178.334 mm,	Y = 132.472 mm,	Z = 10.000 mm,
	W = -166.9346 deg,	P = -43.4564 deg,	R = 37.6052 deg
};
P[234]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 177.492 mm,	Y = 132.977 mm,	Z = 10.000 mm,
	W = -164.5266 deg,	P = -42.8025 deg,	R = 37.8335 deg
};
P[235]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 175.740 mm,	Y = 133.858 mm,	Z = 10.000 mm,
	W = -159.9753 deg,	P = -41.1834 deg,	R = 38.5358 deg
};
P[236]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 174.354 mm,	Y = 134.354 mm,	Z = 10.000 mm,
	W = -156.8205 deg,	P = -39.7179 deg,	R = 39.3003 deg
};
P[237]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 172.926 mm,	Y = 134.712 mm,	Z = 10.000 mm,
	W = -153.9029 deg,	P = -38.0586 deg,	R = 40.2800 deg
};
P[238]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 171.470 mm,	Y = 134.928 mm,	Z = 10.000 mm,
	W = -151.2276 deg,	P = -36.2249 deg,	R = 41.4761 deg
};
P[239]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 170.000 mm,	Y = 135.000 mm,	Z = 10.000 mm,
	W = -148.7934 deg,	P = -34.2356 deg,	R = 42.8834 deg
};
P[240]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -170.000 mm,	Y = 135.000 mm,	Z = 10.000 mm,
	W = -148.7934 deg,	P = -34.2356 deg,	R = 42.8834 deg
};
P[241]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -171.470 mm,	Y = 134.928 mm,	Z = 10.000 mm,
	W = -146.5947 deg,	P = -32.1088 deg,	R = 44.4919 deg
};
P[242]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -172.926 mm,	Y = 134.712 mm,	Z = 10.000 mm,
	W = -144.6228 deg,	P = -29.8611 deg,	R = 46.2882 deg
};
P[243]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -174.354 mm,	Y = 134.354 mm,	Z = 10.000 mm,
	W = -142.8670 deg,	P = -27.5079 deg,	R = 48.2571 deg
};
P[244]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -175.278 mm,	Y = 134.023 mm,	Z = 10.000 mm,
	W = -141.8111 deg,	P = -25.8875 deg,	R = 49.6574 deg
};
P[245]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -177.071 mm,	Y = 133.229 mm,	Z = 10.000 mm,
	W = -139.9592 deg,	P = -22.5397 deg,	R = 52.6460 deg
};
P[246]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -178.334 mm,	Y = 132.472 mm,	Z = 10.000 mm,
	W = -138.7851 deg,	P = -19.9490 deg,	R = 55.0322 deg
};
P[247]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -179.516 mm,	Y = 131.595 mm,	Z = 10.000 mm,
	W = -137.7840 deg,	P = -17.3014 deg,	R = 57.5242 deg
};
P[248]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -180.607 mm,	Y = 130.607 mm,	Z = 10.000 mm,
	W = -136.9471 deg,	P = -14.6066 deg,	R = 60.1059 deg
};
P[249]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -181.595 mm,	Y = 129.516 mm,	Z = 10.000 mm,
	W = -136.2668 deg,	P = -11.8734 deg,	R = 62.7618 deg
};
P[250]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -182.472 mm,	Y = 128.334 mm,	Z = 10.000 mm,
	W = -135.7367 deg,	P = -9.1097 deg,	R = 65.4771 deg
};
P[251]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -182.977 mm,	Y = 127.492 mm,	Z = 10.000 mm,
	W = -135.4642 deg,	P = -7.2542 deg,	R = 67.3131 deg
};
P[252]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -183.858 mm,	Y = 125.740 mm,	Z = 10.000 mm,
	W = -135.1085 deg,	P = -3.5215 deg,	R = 71.0281 deg
};
P[253]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -184.354 mm,	Y = 124.354 mm,	Z = 10.000 mm,
	W = -135.0044 deg,	P = -0.7111 deg,	R = 73.8361 deg
};
P[254]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -184.712 mm,	Y = 122.926 mm,	Z = 10.000 mm,
	W = -135.0386 deg,	P = 2.1011 deg,	R = 76.6475 deg
};
P[255]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -184.928 mm,	Y = 121.470 mm,	Z = 10.000 mm,
	W = -135.2113 deg,	P = 4.9081 deg,	R = 79.4488 deg
};
P[256]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -185.000 mm,	Y = 120.000 mm,	Z = 10.000 mm,
	W = -135.5242 deg,	P = 7.7032 deg,	R = 82.2262 deg
};
P[257]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -185.000 mm,	Y = -120.000 mm,	Z = 10.000 mm,
	W = -135.5242 deg,	P = 7.7032 deg,	R = 82.2262 deg
};
P[258]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -184.928 mm,	Y = -121.470 mm,	Z = 10.000 mm,
	W = -135.9803 deg,	P = 10.4793 deg,	R = 84.9659 deg
};
P[259]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -184.712 mm,	Y = -122.926 mm,	Z = 10.000 mm,
	W = -136.5840 deg,	P = 13.2289 deg,	R = 87.6537 deg
};
P[260]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -184.354 mm,	Y = -124.354 mm,	Z = 10.000 mm,
	W = -137.3408 deg,	P = 15.9442 deg,	R = 90.2748 deg
};
P[261]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -183.858 mm,	Y = -125.740 mm,	Z = 10.000 mm,
	W = -138.2579 deg,	P = 18.6168 deg,	R = 92.8141 deg
};
P[262]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -183.229 mm,	Y = -127.071 mm,	Z = 10.000 mm,
	W = -139.3433 deg,	P = 21.2375 deg,	R = 95.2559 deg
};
P[263]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -182.724 mm,	Y = -127.913 mm,	Z = 10.000 mm,
	W = -140.1651 deg,	P = 22.9509 deg,	R = 96.8215 deg
};
P[264]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -181.595 mm,	Y = -129.516 mm,	Z = 10.000 mm,
	W = -142.0580 deg,	P = 26.2824 deg,	R = 99.7811 deg
};
P[265]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -180.607 mm,	Y = -130.607 mm,	Z = 10.000 mm,
	W = -143.7087 deg,	P = 28.6836 deg,	R = 101.8310 deg
};
P[266]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -179.516 mm,	Y = -131.595 mm,	Z = 10.000 mm,
	W = -145.5699 deg,	P = 30.9864 deg,	R = 103.7165 deg
};
P[267]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -178.334 mm,	Y = -132.472 mm,	Z = 10.000 mm,
	W = -147.6528 deg,	P = 33.1764 deg,	R = 105.4218 deg
};
P[268]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -177.071 mm,	Y = -133.229 mm,	Z = 10.000 mm,
	W = -149.9669 deg,	P = 35.2373 deg,	R = 106.9323 deg
};
P[269]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -175.740 mm,	Y = -133.858 mm,	Z = 10.000 mm,
	W = -152.5198 deg,	P = 37.1520 deg,	R = 108.2362 deg
};
P[270]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -174.354 mm,	Y = -134.354 mm,	Z = 10.000 mm,
	W = -155.3151 deg,	P = 38.9019 deg,	R = 109.3256 deg
};
P[271]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -172.926 mm,	Y = -134.712 mm,	Z = 10.000 mm,
	W = -158.3511 deg,	P = 40.4679 deg,	R = 110.1983 deg
};
P[272]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -171.956 mm,	Y = -134.856 mm,	Z = 10.000 mm,
	W = -160.5047 deg,	P = 41.4000 deg,	R = 110.6619 deg
};
P[273]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = -170.000 mm,	Y = -135.000 mm,	Z = 10.000 mm,
	W = -165.1008 deg,	P = 42.9703 deg,	R = 111.3228 deg
};
P[274]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 170.000 mm,	Y = -135.000 mm,	Z = 10.000 mm,
	W = -165.1008 deg,	P = 42.9703 deg,	R = 111.3228 deg
};
P[275]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, -1',
	X = 170.000 mm,	Y = -106.716 mm,	Z = 38.284 mm,
	W = -165.1008 deg,	P = 42.9703 deg,	R = 111.3228 deg
};
P[276]{
   GP1:
	UF : 1, UT : 1,
	J1= 0.0000 deg,	J2= 0.0000 deg,	J3= 0.0000 deg,
	J4= 0.0000 deg,	J5= 60.0000 deg,	J6= 0.0000 deg
};
P[277]{
   GP1:
	UF : 1, UT : 1,
	J1= 0.0000 deg,	J2= 0.0000 deg,	J3= 0.0000 deg,
	J4= 0.0000 deg,	J5= 60.0000 deg,	J6= 0.0000 deg
};
P[278]{
   GP1:
	UF : 1, UT : 1,
	J1= 0.0000 deg,	J2= 0.0000 deg,	J3= 0.0000 deg,
	J4= 0.0000 deg,	J5= 60.0000 deg,	J6= 0.0000 deg
};
P[279]{
   GP1:
	UF : 1, UT : 1,
	J1= 0.0000 deg,	J2= 0.0000 deg,	J3= 0.0000 deg,
	J4= 0.0000 deg,	J5= 60.0000 deg,	J6= 0.0000 deg
};
P[280]{
   GP1:
	UF : 1, UT : 1,
	J1= 0.0000 deg,	J2= 0.0000 deg,	J3= 0.0000 deg,
	J4= 0.0000 deg,	J5= 60.0000 deg,	J6= 0.0000 deg
};
/END
