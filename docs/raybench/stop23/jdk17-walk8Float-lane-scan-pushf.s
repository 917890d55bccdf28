# JDK 17 C2 code of VectorWalk.walk8Float (commit 7076f6a), the lane scan after a visit: one vucomiss and a pushf/andq/popf fix-up for NaN per lane.
# Made with -XX:+UnlockDiagnosticVMOptions -XX:+PrintAssembly (no hsdis): the [MachCode] hex decoded with objdump, as scripts/annotate-jit.py does.
    7fc46cfe75f8:	49 ba b0 1a 9d 0a 06 	movabs $0x60a9d1ab0,%r10
    7fc46cfe75ff:	00 00 00 
    7fc46cfe7602:	c4 c1 7e 6f 4a 10    	vmovdqu 0x10(%r10),%ymm1
    7fc46cfe7608:	c4 e3 75 4a c0 70    	vblendvps %ymm7,%ymm0,%ymm1,%ymm0
    7fc46cfe760e:	44 8b 9c 24 cc 01 00 	mov    0x1cc(%rsp),%r11d
    7fc46cfe7615:	00 
    7fc46cfe7616:	c4 81 7e 7f 44 dc 10 	vmovdqu %ymm0,0x10(%r12,%r11,8)
    7fc46cfe761d:	44 8b d0             	mov    %eax,%r10d
    7fc46cfe7620:	41 c1 e2 03          	shl    $0x3,%r10d
    7fc46cfe7624:	41 8b c2             	mov    %r10d,%eax
    7fc46cfe7627:	44 8b 94 24 a4 02 00 	mov    0x2a4(%rsp),%r10d
    7fc46cfe762e:	00 
    7fc46cfe762f:	45 85 d2             	test   %r10d,%r10d
    7fc46cfe7632:	0f 86 18 18 00 00    	jbe    0x7fc46cfe8e50
    7fc46cfe7638:	41 83 fa 07          	cmp    $0x7,%r10d
    7fc46cfe763c:	0f 86 0e 18 00 00    	jbe    0x7fc46cfe8e50
    7fc46cfe7642:	c4 c1 79 7e d6       	vmovd  %xmm2,%r14d
    7fc46cfe7647:	44 8b 9c 24 cc 01 00 	mov    0x1cc(%rsp),%r11d
    7fc46cfe764e:	00 
    7fc46cfe764f:	c4 81 7a 10 44 dc 2c 	vmovss 0x2c(%r12,%r11,8),%xmm0
    7fc46cfe7656:	c4 81 7a 10 54 dc 10 	vmovss 0x10(%r12,%r11,8),%xmm2
    7fc46cfe765d:	b9 01 00 00 00       	mov    $0x1,%ecx
    7fc46cfe7662:	45 33 d2             	xor    %r10d,%r10d
    7fc46cfe7665:	c5 f8 2e 05 73 f5 ff 	vucomiss -0xa8d(%rip),%xmm0        # 0x7fc46cfe6be0
    7fc46cfe766c:	ff 
    7fc46cfe766d:	7b 0a                	jnp    0x7fc46cfe7679
    7fc46cfe766f:	9c                   	pushf
    7fc46cfe7670:	48 81 24 24 2b ff ff 	andq   $0xffffffffffffff2b,(%rsp)
    7fc46cfe7677:	ff 
    7fc46cfe7678:	9d                   	popf
    7fc46cfe7679:	41 0f 44 ca          	cmove  %r10d,%ecx
    7fc46cfe767d:	bf 01 00 00 00       	mov    $0x1,%edi
    7fc46cfe7682:	45 33 db             	xor    %r11d,%r11d
    7fc46cfe7685:	c5 f8 2e 15 53 f5 ff 	vucomiss -0xaad(%rip),%xmm2        # 0x7fc46cfe6be0
    7fc46cfe768c:	ff 
    7fc46cfe768d:	7b 0a                	jnp    0x7fc46cfe7699
    7fc46cfe768f:	9c                   	pushf
    7fc46cfe7690:	48 81 24 24 2b ff ff 	andq   $0xffffffffffffff2b,(%rsp)
    7fc46cfe7697:	ff 
    7fc46cfe7698:	9d                   	popf
    7fc46cfe7699:	41 0f 44 fb          	cmove  %r11d,%edi
    7fc46cfe769d:	44 8b 94 24 cc 01 00 	mov    0x1cc(%rsp),%r10d
    7fc46cfe76a4:	00 
    7fc46cfe76a5:	c4 81 7a 10 44 d4 28 	vmovss 0x28(%r12,%r10,8),%xmm0
    7fc46cfe76ac:	c4 81 7a 10 54 d4 14 	vmovss 0x14(%r12,%r10,8),%xmm2
    7fc46cfe76b3:	41 ba 01 00 00 00    	mov    $0x1,%r10d
    7fc46cfe76b9:	45 33 c0             	xor    %r8d,%r8d
    7fc46cfe76bc:	c5 f8 2e 05 1c f5 ff 	vucomiss -0xae4(%rip),%xmm0        # 0x7fc46cfe6be0
    7fc46cfe76c3:	ff 
    7fc46cfe76c4:	7b 0a                	jnp    0x7fc46cfe76d0
    7fc46cfe76c6:	9c                   	pushf
    7fc46cfe76c7:	48 81 24 24 2b ff ff 	andq   $0xffffffffffffff2b,(%rsp)
    7fc46cfe76ce:	ff 
    7fc46cfe76cf:	9d                   	popf
    7fc46cfe76d0:	45 0f 44 d0          	cmove  %r8d,%r10d
    7fc46cfe76d4:	41 bb 01 00 00 00    	mov    $0x1,%r11d
    7fc46cfe76da:	c5 f8 2e 15 fe f4 ff 	vucomiss -0xb02(%rip),%xmm2        # 0x7fc46cfe6be0
    7fc46cfe76e1:	ff 
    7fc46cfe76e2:	7b 0a                	jnp    0x7fc46cfe76ee
    7fc46cfe76e4:	9c                   	pushf
    7fc46cfe76e5:	48 81 24 24 2b ff ff 	andq   $0xffffffffffffff2b,(%rsp)
    7fc46cfe76ec:	ff 
    7fc46cfe76ed:	9d                   	popf
    7fc46cfe76ee:	45 0f 44 d8          	cmove  %r8d,%r11d
    7fc46cfe76f2:	44 8b 8c 24 cc 01 00 	mov    0x1cc(%rsp),%r9d
    7fc46cfe76f9:	00 
    7fc46cfe76fa:	c4 81 7a 10 4c cc 24 	vmovss 0x24(%r12,%r9,8),%xmm1
    7fc46cfe7701:	45 8b c1             	mov    %r9d,%r8d
    7fc46cfe7704:	c4 81 7a 10 44 c4 20 	vmovss 0x20(%r12,%r8,8),%xmm0
    7fc46cfe770b:	bb 01 00 00 00       	mov    $0x1,%ebx
    7fc46cfe7710:	45 33 c9             	xor    %r9d,%r9d
    7fc46cfe7713:	c5 f8 2e 0d c5 f4 ff 	vucomiss -0xb3b(%rip),%xmm1        # 0x7fc46cfe6be0
    7fc46cfe771a:	ff 
    7fc46cfe771b:	7b 0a                	jnp    0x7fc46cfe7727
    7fc46cfe771d:	9c                   	pushf
    7fc46cfe771e:	48 81 24 24 2b ff ff 	andq   $0xffffffffffffff2b,(%rsp)
    7fc46cfe7725:	ff 
    7fc46cfe7726:	9d                   	popf
    7fc46cfe7727:	41 0f 44 d9          	cmove  %r9d,%ebx
    7fc46cfe772b:	be 01 00 00 00       	mov    $0x1,%esi
    7fc46cfe7730:	c5 f8 2e 05 a8 f4 ff 	vucomiss -0xb58(%rip),%xmm0        # 0x7fc46cfe6be0
    7fc46cfe7737:	ff 
    7fc46cfe7738:	7b 0a                	jnp    0x7fc46cfe7744
    7fc46cfe773a:	9c                   	pushf
    7fc46cfe773b:	48 81 24 24 2b ff ff 	andq   $0xffffffffffffff2b,(%rsp)
    7fc46cfe7742:	ff 
    7fc46cfe7743:	9d                   	popf
    7fc46cfe7744:	41 0f 44 f1          	cmove  %r9d,%esi
    7fc46cfe7748:	c4 81 7a 10 44 c4 1c 	vmovss 0x1c(%r12,%r8,8),%xmm0
    7fc46cfe774f:	c4 81 7a 10 54 c4 18 	vmovss 0x18(%r12,%r8,8),%xmm2
    7fc46cfe7756:	41 b8 01 00 00 00    	mov    $0x1,%r8d
    7fc46cfe775c:	45 33 c9             	xor    %r9d,%r9d
    7fc46cfe775f:	c5 f8 2e 05 79 f4 ff 	vucomiss -0xb87(%rip),%xmm0        # 0x7fc46cfe6be0
    7fc46cfe7766:	ff 
    7fc46cfe7767:	7b 0a                	jnp    0x7fc46cfe7773
    7fc46cfe7769:	9c                   	pushf
    7fc46cfe776a:	48 81 24 24 2b ff ff 	andq   $0xffffffffffffff2b,(%rsp)
    7fc46cfe7771:	ff 
    7fc46cfe7772:	9d                   	popf
    7fc46cfe7773:	45 0f 44 c1          	cmove  %r9d,%r8d
    7fc46cfe7777:	ba 01 00 00 00       	mov    $0x1,%edx
    7fc46cfe777c:	c5 f8 2e 15 5c f4 ff 	vucomiss -0xba4(%rip),%xmm2        # 0x7fc46cfe6be0
    7fc46cfe7783:	ff 
    7fc46cfe7784:	7b 0a                	jnp    0x7fc46cfe7790
    7fc46cfe7786:	9c                   	pushf
    7fc46cfe7787:	48 81 24 24 2b ff ff 	andq   $0xffffffffffffff2b,(%rsp)
    7fc46cfe778e:	ff 
    7fc46cfe778f:	9d                   	popf
    7fc46cfe7790:	41 0f 44 d1          	cmove  %r9d,%edx
    7fc46cfe7794:	c1 e1 07             	shl    $0x7,%ecx
    7fc46cfe7797:	c1 e2 02             	shl    $0x2,%edx
    7fc46cfe779a:	41 c1 e0 03          	shl    $0x3,%r8d
    7fc46cfe779e:	c1 e6 04             	shl    $0x4,%esi
    7fc46cfe77a1:	c1 e3 05             	shl    $0x5,%ebx
    7fc46cfe77a4:	41 d1 e3             	shl    %r11d
    7fc46cfe77a7:	41 0b fb             	or     %r11d,%edi
    7fc46cfe77aa:	0b fa                	or     %edx,%edi
    7fc46cfe77ac:	41 0b f8             	or     %r8d,%edi
    7fc46cfe77af:	0b fe                	or     %esi,%edi
